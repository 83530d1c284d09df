#!/usr/bin/env bash
# Screening runs of the CPM model options on the Table 3 bed (issue 22):
# each run is a copy of cases/goldschmidt with fix cpm keywords appended,
# run for END seconds by validation/run-part.sh, then reduced to the
# metrics of docs/validation.md over the window 2-END s against the DEM
# reference. Runs go two at a time (one per core); a finished run (DONE)
# is not run again, so a stopped screening resumes where it was.
#
#   validation/screen.sh OUT END NAME "KEYWORDS" [NAME "KEYWORDS" ...]
#     OUT       folder for the runs (OUT/NAME/run) and metrics (OUT/NAME.json)
#     END       simulated end time [s] (5 for screening, 20 for the full window)
#     NAME      a label, KEYWORDS the fix cpm keywords added ('' for none);
#               what follows ';;' in KEYWORDS is appended to the case's
#               CFD/constant/couplingProperties (e.g. 'pressureGradientAtParticles face;')
#   CFDCPM_SCREEN_JOBS  runs at a time (default 2)
#   CFDCPM_SCREEN_FROM  the window start [s] (default 2)
#   CFDCPM_SCREEN_ARGS  more Allrun arguments for every run, e.g. '--np 2'
#                       (a second trajectory: the cell sums add in another order)
#
# The table of the results: /usr/bin/python3 validation/quick_table.py OUT/*.json
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
[ $# -ge 4 ] && [ $(( ($# - 2) % 2 )) -eq 0 ] || { sed -n '2,18p' "$0" >&2; exit 2; }
out=$(mkdir -p "$1" && cd "$1" && pwd); end=$2; shift 2
from=${CFDCPM_SCREEN_FROM:-2}
build=${CFDCPM_BUILD_DIR:-$root/build}
[ -x "$build/bin/cpmFoam" ] || { echo "screen: no $build/bin/cpmFoam: build first (scripts/build.sh)" >&2; exit 2; }
# what scripts/run-validation.sh sets for its parts
export PATH="$build/bin:$PATH" WM_PROJECT_DIR=${WM_PROJECT_DIR:-/usr/share/openfoam}
export CFDCPM_CASES_COMMON=$root/cases/common CFDCPM_SCRIPTS=$root/scripts
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1

one() {   # NAME KEYWORDS
  local name=$1 keywords=${2%%;;*} coupling="" case_dir="$out/$1/case"
  case "$2" in *";;"*) coupling=${2#*;;} ;; esac
  rm -rf "$case_dir"
  mkdir -p "$out/$name"
  cp -r "$root/cases/goldschmidt" "$case_dir"
  local script="$case_dir/DEM/in.liggghts_cpm"
  grep -q 'vtk 2500 post/cpm_cells$' "$script" || { echo "screen: $script has no fix cpm line to extend" >&2; return 1; }
  [ -z "$keywords" ] || sed -i "s|vtk 2500 post/cpm_cells\$|vtk 2500 post/cpm_cells $keywords|" "$script"
  [ -z "$coupling" ] || echo "$coupling" >> "$case_dir/CFD/constant/couplingProperties"
  echo "screen: $name: fix cpm ... $keywords${coupling:+; couplingProperties: $coupling}" >&2
  bash "$root/validation/run-part.sh" "$out/$name/run" "$case_dir" cpmfoam cpm --stress ss --end "$end" ${CFDCPM_SCREEN_ARGS:-} \
    > "$out/$name/run-part.log" 2>&1 || { echo "screen: $name failed (see $out/$name/run-part.log)" >&2; return 1; }
  /usr/bin/python3 "$root/validation/validate.py" metrics --case goldschmidt --part cpm-ss --run "$out/$name/run" \
    -o "$out/$name.json" --window "$from" "$end" > "$out/$name/metrics.log" 2>&1 ||
    { echo "screen: $name: metrics failed (see $out/$name/metrics.log)" >&2; return 1; }
  echo "$2" > "$out/$name.keywords"
  echo "screen: $name done" >&2
}
export -f one
export root out end from CFDCPM_SCREEN_ARGS
printf '%s\0' "$@" | xargs -0 -n 2 -P "${CFDCPM_SCREEN_JOBS:-2}" bash -c 'one "$0" "$1"'
