#!/usr/bin/env bash
# A cpmFoam case run twice to time T2, with restart pairs every W: once
# uninterrupted (WORK/ref), once stopped and resumed with run-app.sh --resume
# (WORK/run); then check_restart.py compares them (docs/cpmFoam.md, "Restart").
#   restart-case.sh BIN_DIR CASE_SRC WORK NP HOW T1 T2 W DUMP_EVERY PARTICLES [--identical] -- [KEY=VALUE ...]
# HOW: stop  the first run ends at T1 (a write time);
#      kill  SIGKILL halfway between the writes at T1 and T1 + W (np 1);
#      term  SIGTERM to run-app.sh halfway between them: cpmFoam writes a
#            pair at that step and stops, and the resumed run starts there.
# KEY=VALUE as for run-coupled-case.sh (mode=dem ...). The particles are
# dumped every DUMP_EVERY LIGGGHTS steps (CFD/dump_<step>.txt, sorted by id: the
# resumed run writes the dump of its first step again, in its own atom order).
set -euo pipefail
bin=$(cd "$1" && pwd); src=$2; work=$3; np=$4; how=$5; t1=$6; t2=$7; w=$8; dump=$9; particles=${10}
shift 10
identical=()
[ "${1:-}" = --identical ] && { identical=(--identical); shift; }
[ "${1:-}" = -- ] && shift
here=$(cd "$(dirname "$0")" && pwd)
common=$(cd "$here/../../cases/common" && pwd)
mode=cpm
for kv in "$@"; do [ "${kv%%=*}" = mode ] && mode=${kv#*=}; done
# pairs every W seconds: the cases count writes in time steps (writeControl timeStep)
dt=$(sed -n 's/^deltaT *\([^;]*\);.*/\1/p' "$src/CFD/system/controlDict")
every=$(awk -v w="$w" -v dt="$dt" 'BEGIN { printf "%d", w / dt + 0.5 }')
edits=("edit=CFD/system/controlDict:s/^writeControl .*/writeControl timeStep;/"
       "edit=CFD/system/controlDict:s/^writeInterval .*/writeInterval $every;/"
       "edit=CFD/system/controlDict:s/^writeFormat .*/writeFormat binary;/"
       "edit=DEM/in.liggghts_$mode:\$a dump restartcheck all custom $dump dump_*.txt id x y z vx vy vz"
       "edit=DEM/in.liggghts_$mode:\$a dump_modify restartcheck sort id")
export PATH="$bin:$PATH" WM_PROJECT_DIR=${WM_PROJECT_DIR:-/usr/share/openfoam}
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 CFDCPM_MPIRUN_ARGS=--oversubscribe
mkdir -p "$work"
run_case_args() { local name=$1 end=$2; shift 2; bash "$here/run-coupled-case.sh" "$bin" "$src" "$work/$name" "$np" endTime="$end" "${edits[@]}" "$@"; }

echo "== uninterrupted run to $t2 s"
run_case_args ref "$t2" "$@" > "$work/ref.out" 2>&1 || { tail -n 30 "$work/ref.out"; exit 1; }

echo "== run stopped ($how) after $t1 s"
if [ "$how" = stop ]; then
  run_case_args run "$t1" "$@" > "$work/run.out" 2>&1 || { tail -n 30 "$work/run.out"; exit 1; }
else
  rm -rf "$work/run"
  run_case_args run "$t2" "$@" > "$work/run.out" 2>&1 &
  top=$!
  at=$(awk -v a="$t1" -v b="$w" 'BEGIN { printf "%.10g", a + b / 2 }')
  log=$work/run/CFD/log.cpmFoam
  for _ in $(seq 1 6000); do
    grep -q "^Time = $at\$" "$log" 2>/dev/null && break
    kill -0 "$top" 2>/dev/null || { echo "the run ended before t = $at"; tail -n 30 "$work/run.out"; exit 1; }
    sleep 0.05
  done
  descendants() { local c; for c in $(pgrep -P "$1" || true); do echo "$c"; descendants "$c"; done; }
  app=""
  for c in $(descendants "$top"); do
    ps -o args= -p "$c" | grep -q "run-app.sh" && { app=$c; break; }
  done
  solver=$(pgrep -P "$app" || true)
  [ -n "$app" ] && [ -n "$solver" ] || { echo "no run-app.sh/cpmFoam process under $top"; exit 1; }
  if [ "$how" = kill ]; then kill -KILL "$solver"; else kill -TERM "$app"; fi
  echo "sent SIG$([ "$how" = kill ] && echo KILL || echo TERM) at t = $at s"
  wait "$top" || true
fi
( cd "$work/run/CFD" && ls restart )
echo "== resumed to $t2 s"
cd "$work/run/CFD"
from=$(bash "$common/resume-case.sh" .)
echo "resuming from t = $from s"
if [ "$how" = kill ] && [ "$from" != "$t1" ]; then echo "the kill came after the next write ($from)"; exit 1; fi
sed -i "s/^endTime .*/endTime         $t2;/" system/controlDict
bash "$common/run-app.sh" --resume "$np" cpmFoam || { tail -n 30 log.cpmFoam; exit 1; }
if [ "$how" = term ]; then   # the write schedule goes on from step 0, not from the signal's time
  next=$(awk -v a="$t1" -v b="$w" 'BEGIN { printf "%.10g", a + b }')
  [ -d "$next" ] || [ -d "processor0/$next" ] \
    || { echo "no time folder $next after the resume: the write schedule moved"; ls . processor0 2>/dev/null; exit 1; }
  echo "the resumed run wrote $next, on the schedule of the stopped one"
fi
kept=$(find restart -name '*.complete' | wc -l)   # keepRestarts 2 (the default): the newest two pairs
[ "$kept" -le 2 ] || { echo "restart/ keeps $kept pairs, not the newest 2"; ls restart; exit 1; }
python3 "$here/check_restart.py" "$work/ref" "$work/run" --time "$t2" --dt "$dt" --particles "$particles" "${identical[@]}"
