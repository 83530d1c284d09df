#!/usr/bin/env bash
# The Allrun of a cpmFoam case, CPM or DEM from the same case folder:
#   cases/common/allrun.sh CASE_DIR NAME MASS AREA FULL_TIME [ARGS...]
# (a case's Allrun calls it with its folder, its name, the bed's mass [kg]
# and cross-section [m^2] for the pressure-drop plot, and the paper's run
# time for --full). ARGS, as the user gives them to the case's Allrun:
#   ./Allrun [cpm|dem] [--full] [--end T] [--np N] [--stress ss|hc|lun] [--cells NX NY NZ]
#   ./Allrun --resume [--end T] [--np N]
#     cpm|dem  particle mode (default cpm): DEM/in.liggghts_<mode>
#     --resume continue a stopped run (time limit, SIGTERM, kill, crash) from
#              its newest complete restart pair (CFD/restart/<t>.complete):
#              same mode, grid and rank count; --end may extend it
#     --full   the paper's run time FULL_TIME (default: 1 s)
#     --end T  any end time [s]
#     --np N   N MPI ranks (decomposePar; LIGGGHTS gets the same processor grid)
#     --decompose SPEC  simple:AxBxC or scotch (default: the case's
#              decomposeParDict, its split axis taking N; run-app.sh)
#     --stress the CPM particle stress model (default: the script's, ss)
#     --cells  the CFD grid (default: the case's blockMeshDict); fix cpm gets
#              the same cells in CPM mode
# Output in CFD/: time folders (U, p, voidfraction, Us, Ksl), post/ (particle
# and CPM cell VTK files), postProcessing/pressureDrop.dat, log.cpmFoam,
# log.liggghts; restart/ holds the particles of the newest write times
# (docs/cpmFoam.md, "Restart"). SIGTERM or SIGUSR1 (a batch job's time
# limit) makes cpmFoam write a restart pair at its next step and stop:
# --resume goes on from there.
set -euo pipefail
here=$(cd "$1" && pwd); name=$2; mass=$3; area=$4; full=$5; shift 5
mode=""; end=""; np=1; stress=""; cells=""; resume=0; decompose=()
while [ $# -gt 0 ]; do
  case "$1" in
    cpm|dem) mode=$1; shift ;;
    --resume) resume=1; shift ;;
    --full) end=$full; shift ;;
    --end) end=$2; shift 2 ;;
    --np) np=$2; shift 2 ;;
    --decompose) decompose=(--decompose "$2"); shift 2 ;;
    --stress)
      case "${2:-}" in ss|hc|lun) stress=$2 ;; *) echo "Allrun: --stress '${2:-}' is not ss, hc or lun" >&2; exit 2 ;; esac
      shift 2 ;;
    --cells)
      cells="${2:-} ${3:-} ${4:-}"
      [[ "$cells" =~ ^[1-9][0-9]*\ [1-9][0-9]*\ [1-9][0-9]*$ ]] \
        || { echo "Allrun: --cells needs three positive whole numbers NX NY NZ, got '$cells'" >&2; exit 2; }
      shift 4 ;;
    *) echo "Allrun: unknown argument '$1' (use cpm|dem, --full, --end T, --np N, --stress M, --cells NX NY NZ, --decompose SPEC, --resume)" >&2; exit 2 ;;
  esac
done
common=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
old_results=$(cd "$here/CFD" && ls -d [0-9]* processor* restart 2>/dev/null | grep -vx 0 || true)
if [ "$resume" = 1 ]; then
  # the stopped run's set-up stays: only its end time may change
  [ -z "$stress$cells" ] || { echo "Allrun: --resume keeps the stopped run's --stress and --cells" >&2; exit 2; }
  was=$(sed -n 's/^particleMode *\([a-z]*\);.*/\1/p' "$here/CFD/constant/couplingProperties")
  [ -z "$mode" ] || [ "$mode" = "$was" ] \
    || { echo "Allrun: --resume: the stopped run is in $was mode, not $mode" >&2; exit 2; }
  mode=$was
  cd "$here/CFD"
  from=$(bash "$common/resume-case.sh" .)
  [ -z "$end" ] || sed -i "s/^endTime .*/endTime         $end;/" system/controlDict
  end=$(sed -n 's/^endTime *\([^;]*\);.*/\1/p' system/controlDict)
  if ! awk -v a="$from" -v b="$end" 'BEGIN { exit !(a + 0 < b - 1e-9) }'; then
    echo "$name: the run is at its end time $end s already; --end T extends it"
    exit 0
  fi
  echo "$name: resuming the $mode run at t = $from s, to $end s, $np rank(s); progress in $here/CFD/log.cpmFoam"
else
  # a new run here would mix its results with the old ones: refuse, and
  # never delete results (--resume continues them)
  if [ -n "$old_results" ]; then
    echo "Allrun: $here/CFD already holds results ($(echo $old_results | head -c 80)...);" \
         "continue them with --resume, or move them away or run in a fresh copy (scripts/run-main.sh does)" >&2
    exit 1
  fi
  mode=${mode:-cpm}; end=${end:-1}
  bash "$common/prepare-case.sh" "$here"
  cd "$here/CFD"
fi
if [ "$resume" = 0 ]; then
  sed -i "s/^\(particleMode *\)[^;]*;/\1$mode;/" constant/couplingProperties   # keeps the comment
  sed -i "s/^endTime .*/endTime         $end;/" system/controlDict
  if [ -n "$stress" ]; then
    sed -i "s/ stress [a-z]* / stress $stress /" ../DEM/in.liggghts_cpm
    grep -q " stress $stress " ../DEM/in.liggghts_cpm || { echo "Allrun: no 'stress' keyword in DEM/in.liggghts_cpm" >&2; exit 1; }
  fi
  if [ -n "$cells" ]; then
    sed -i "s/^\(blocks (hex ([0-7 ]*) (\)[0-9 ]*)/\1$cells)/" system/blockMeshDict
    sed -i "s/ cells [0-9]* [0-9]* [0-9]* / cells $cells /" ../DEM/in.liggghts_cpm
    grep -q "($cells) simpleGrading" system/blockMeshDict || { echo "Allrun: --cells: no 'blocks (hex ...)' line in system/blockMeshDict" >&2; exit 1; }
  fi
  mkdir -p post postProcessing
  echo "$name: $mode mode${stress:+ ($stress)}, $end s simulated, $np rank(s)${cells:+, cells $cells}; progress in $here/CFD/log.cpmFoam"
fi
resume_flag=(); [ "$resume" = 1 ] && resume_flag=(--resume)
# progress: the solver's coupling log line (time, steps/s, ETA, particles);
# a SIGTERM or SIGUSR1 reaches cpmFoam as SIGUSR1 (run-lib.sh): it writes a
# restart pair and stops
last=""
progress() {
  local line
  line=$(grep "cpmFoam: t =" log.cpmFoam 2>/dev/null | tail -n 1 || true)
  if [ -n "$line" ] && [ "$line" != "$last" ]; then echo "$line"; last=$line; fi
}
# shellcheck source=run-lib.sh
. "$common/run-lib.sh"
status=0
run_forwarding --every 2 progress bash "$common/run-app.sh" "${resume_flag[@]}" "${decompose[@]}" "$np" cpmFoam \
  || status=$?
progress
[ "$status" = 0 ] || { echo "$name: cpmFoam failed:"; tail -n 40 log.cpmFoam; exit 1; }
reached=$(bash "$common/resume-case.sh" --newest . 2>/dev/null || true)
if [ -n "$reached" ] && awk -v a="$reached" -v b="$end" 'BEGIN { exit !(a + 0 < b - 1e-9) }'; then
  echo "$name: stopped at t = $reached s, before the end time $end s (signal); continue with ./Allrun --resume"
fi
grep "cpmFoam: wall time split" log.cpmFoam | tail -n 1 || true
# a plot of the pressure drop against the bed weight (numpy/matplotlib from Debian)
scripts=${CFDCPM_SCRIPTS:-$common/../../scripts}
py=/usr/bin/python3
[ -x "$py" ] || py=python3
"$py" "$scripts/plot-pressure-drop.py" postProcessing/pressureDrop.dat --mass "$mass" --area "$area" \
    --out pressureDrop.png \
  || echo "$name: no plot (needs python3-numpy and python3-matplotlib)"
