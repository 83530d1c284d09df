#!/usr/bin/env bash
# The A/B comparison of the validation issue, one command:
#   scripts/run-validation.sh [--quick] [CASE] [options]
# runs CPM-SS, CPM-HC and (with --fresh-dem, or where no reference is
# committed) DEM on cases/CASE, and OpenFOAM's MPPICFoam Goldschmidt tutorial
# as the MP-PIC column, then writes out/validation/<case>/report.md with the
# metrics, the tolerance checks of CPM-SS against DEM and the plots.
#   CASE           goldschmidt (default; the paper's 20 s, averaged over 2-20 s)
#   --quick        the quick bed (validation/cases/quick: 3,450 particles,
#                  1 s, a minute or two of wall time per column), for tests
#   --fresh-dem    run DEM (on the CPM grid) too, rather than use
#                  validation/reference/<case>/dem.json
#   --fine-dem     run DEM on the paper's CFD-DEM grid (2 x 30 x 90) too
#   --no-mppic     leave out the MP-PIC column
#   --parts "P..." run exactly these parts (cpm-ss cpm-hc dem dem-fine mppic)
#   --end T        simulated time of every run (default: the case's)
#   --window T0 T1 averaging window (default: the case's)
#   --jobs N       parts run side by side, one core each (default: 2)
#   --report-only  no runs: report what out/validation/<case>/runs holds
#   --no-build     neither install nor build (the tests: the build is there)
# A part whose folder has DONE is not run again, so an interrupted comparison
# resumes where it stopped (an unfinished part starts again; the old folder
# is kept as <part>.incomplete.<date>).
# Exit status: 0 every tolerance holds, 3 some do not (the report says which),
# 1 a run or the reduction failed, 2 bad arguments.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=${CFDCPM_BUILD_DIR:-$root/build}
case_name=goldschmidt; quick=0; fresh_dem=0; fine_dem=0; mppic=1; parts=""; end=""; window=(); jobs=2; report_only=0; no_build=0
while [ $# -gt 0 ]; do
  case "$1" in
    --quick) quick=1; shift ;;
    --fresh-dem) fresh_dem=1; shift ;;
    --fine-dem) fine_dem=1; shift ;;
    --no-mppic) mppic=0; shift ;;
    --parts) parts=$2; shift 2 ;;
    --end) end=$2; shift 2 ;;
    --window) window=(--window "$2" "$3"); shift 3 ;;
    --jobs) jobs=$2; shift 2 ;;
    --report-only) report_only=1; shift ;;
    --no-build) no_build=1; shift ;;
    -h|--help) sed -n '2,27p' "$0"; exit 0 ;;
    -*) echo "run-validation.sh: unknown option '$1' (see --help)" >&2; exit 2 ;;
    *) case_name=$1; shift ;;
  esac
done
[ "$quick" -eq 1 ] && case_name=quick
py=/usr/bin/python3
validate=("$py" "$root/validation/validate.py")

# the case's settings, from the pipeline's own table (validation/cfdcpm_validation/cases.py)
settings=$("$py" - "$root/validation" "$case_name" <<'PY'
import sys
sys.path.insert(0, sys.argv[1])
from cfdcpm_validation import cases
try:
    c = cases.get_case(sys.argv[2])
except KeyError as e:
    sys.exit(f"run-validation.sh: {e.args[0]}")
print(c.source, c.end, c.reference_end, c.mppic_end, " ".join(map(str, c.cells)), " ".join(map(str, c.fine_cells)),
      c.overlay or "-")
PY
) || exit 2
read -r source case_end ref_end mppic_end nx ny nz fx fy fz overlay <<< "$settings"
if [ -n "$end" ]; then
  case_end=$end; ref_end=$end
  # a case without an MP-PIC column (the quick bed) keeps none
  [ "$mppic_end" != "0.0" ] && [ "$mppic_end" != "0" ] && mppic_end=$end
fi

out=${CFDCPM_OUT:-$root/out}/validation/$case_name
runs=$out/runs
mkdir -p "$runs"

if [ -z "$parts" ]; then
  parts="cpm-ss cpm-hc"
  if [ "$fresh_dem" -eq 1 ] || [ ! -f "$root/validation/reference/$case_name/dem.json" ]; then parts="$parts dem"; fi
  [ "$fine_dem" -eq 1 ] && parts="$parts dem-fine"
  [ "$mppic" -eq 1 ] && [ "$mppic_end" != "0.0" ] && [ "$mppic_end" != "0" ] && parts="$parts mppic"
fi

if [ "$report_only" -eq 0 ]; then
  if [ "$no_build" -eq 0 ]; then
    bash "$root/scripts/setup-deps.sh"
    bash "$root/scripts/build.sh"
  fi
  [ -x "$build/bin/cpmFoam" ] || { echo "run-validation.sh: no $build/bin/cpmFoam: build first (scripts/build.sh)" >&2; exit 1; }
  export PATH="$build/bin:$PATH" WM_PROJECT_DIR=${WM_PROJECT_DIR:-/usr/share/openfoam}
  export CFDCPM_CASES_COMMON=$root/cases/common CFDCPM_SCRIPTS=$root/scripts
  export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
  [ "$overlay" != "-" ] && export OVERLAY=$root/validation/cases/$overlay/overlay
  tutorial=/usr/share/doc/openfoam-examples/examples/lagrangian/MPPICFoam/Goldschmidt
  part_command() {   # the run-part.sh arguments of a part
    case "$1" in
      cpm-ss)   echo "$root/cases/$source cpmfoam cpm --stress ss --end $case_end --cells $nx $ny $nz" ;;
      cpm-hc)   echo "$root/cases/$source cpmfoam cpm --stress hc --end $case_end --cells $nx $ny $nz" ;;
      dem)      echo "$root/cases/$source cpmfoam dem --end $ref_end --cells $nx $ny $nz" ;;
      dem-fine) echo "$root/cases/$source cpmfoam dem --end $ref_end --cells $fx $fy $fz" ;;
      mppic)    echo "$tutorial mppic $mppic_end 0.05" ;;
      *) echo "run-validation.sh: unknown part '$1' (cpm-ss cpm-hc dem dem-fine mppic)" >&2; return 2 ;;
    esac
  }
  for p in $parts; do part_command "$p" > /dev/null || exit 2; done
  if [[ " $parts " == *" mppic "* ]] && [ ! -d "$tutorial" ]; then
    echo "run-validation.sh: the MP-PIC column needs Debian's openfoam-examples ($tutorial); scripts/setup-deps.sh installs it" >&2
    exit 1
  fi
  echo "run-validation.sh: $case_name: parts $parts, $jobs side by side; runs in $runs"
  failed=0
  pids=()
  for p in $parts; do
    while [ "$(jobs -rp | wc -l)" -ge "$jobs" ]; do sleep 2; done
    # shellcheck disable=SC2046
    ( bash "$root/validation/run-part.sh" "$runs/$p" $(part_command "$p") ) &
    pids+=($!)
    [ "$jobs" -gt 1 ] && sleep 1
  done
  for pid in "${pids[@]}"; do wait "$pid" || failed=1; done
  [ "$failed" -eq 0 ] || { echo "run-validation.sh: a part failed (see above); the report covers the complete ones" >&2; }
fi

# a run of only some parts (the DEM reference, say) has nothing to check
compare=()
[[ " $parts " == *" cpm-ss "* ]] || compare=(--allow-no-comparison)
set +e
"${validate[@]}" report --case "$case_name" --runs "$runs" --out "$out" "${window[@]}" "${compare[@]}"
status=$?
set -e
[ "${failed:-0}" -eq 1 ] && [ "$status" -eq 0 ] && status=1
exit "$status"
