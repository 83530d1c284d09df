#!/usr/bin/env bash
# Resuming goes wrong with a message that names the problem (issue 12):
#   resume-errors.sh BIN_DIR WORK
# 1. a script that creates its particles instead of reading the restart;
# 2. a start time whose pair has no .complete marker (half written);
# 3. resume-case.sh on a case with no complete pair;
# 4. run-app.sh --resume on another rank count than the stopped run's;
# 5. a script that reads the restart and then runs a step of its own;
# and a resume from an older pair removes the newer ones.
set -uo pipefail
bin=$(cd "$1" && pwd); work=$2
here=$(cd "$(dirname "$0")" && pwd)
common=$(cd "$here/../../cases/common" && pwd)
cases=$(cd "$here/../../cases/tests" && pwd)
export PATH="$bin:$PATH" WM_PROJECT_DIR=${WM_PROJECT_DIR:-/usr/share/openfoam}
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
failed=0
expect() {   # expect NAME MESSAGE COMMAND...: COMMAND fails and prints MESSAGE (stdout, stderr or log.cpmFoam)
  local name=$1 message=$2; shift 2
  if "$@" > "$work/$name.out" 2>&1; then echo "FAILED $name: no error"; failed=1; return; fi
  if grep -qF -- "$message" "$work/$name.out" log.cpmFoam 2>/dev/null; then echo "ok $name"
  else echo "FAILED $name: missing message: $message"; tail -n 15 "$work/$name.out"; failed=1; fi
}
rm -rf "$work"; mkdir -p "$work"
# settling's script has no resume branch; two writes, at 0.001 and 0.002
bash "$here/run-coupled-case.sh" "$bin" "$cases/settling" "$work/case" 1 endTime=0.002 \
  "edit=CFD/system/controlDict:s/^writeInterval .*/writeInterval 0.001;/" > "$work/first.out" 2>&1 \
  || { tail -n 20 "$work/first.out"; exit 1; }
cd "$work/case/CFD"
[ -f restart/0.002.complete ] && [ -f restart/0.002.liggghts ] || { echo "no restart pair at 0.002"; ls restart; exit 1; }

# an older pair resumed by hand: the newer pair of the abandoned run goes
# (its marker would otherwise still say complete while this run rewrites it)
cp -r "$work/case" "$work/older" && ( cd "$work/older/CFD" \
  && sed -i 's/^startTime .*/startTime 0.001;/; s/^endTime .*/endTime 0.003;/' system/controlDict \
  && bash "$common/run-app.sh" --resume 1 cpmFoam > /dev/null 2>&1 || true )
if [ -e "$work/older/CFD/restart/0.002.complete" ] || ! grep -q "later than the resumed time" "$work/older/CFD/log.cpmFoam"; then
  echo "FAILED older_pair: the later pair was not removed"; failed=1
else
  echo "ok older_pair"
fi

# a script that reads the pair and then runs a step of its own (CFDEM's
# final `run 1`), DEM mode: the stop says so, and what to change
bash "$here/run-coupled-case.sh" "$bin" "$cases/settling" "$work/runs_after_read" 1 endTime=0.001 mode=dem \
  "edit=CFD/system/controlDict:s/^writeInterval .*/writeInterval 0.001;/" \
  'edit=DEM/in.setup:/^region/i if "${cpm_resume} > 0" then "jump SELF resume"' \
  'edit=DEM/in.setup:/^set /a jump SELF created\nlabel resume\nread_restart ${cpm_restart_file}\nlabel created' \
  > "$work/runs_after_read.out" 2>&1 || { tail -n 20 "$work/runs_after_read.out"; exit 1; }
( cd "$work/runs_after_read/CFD" && echo "run 1" >> ../DEM/in.liggghts_dem \
  && sed -i 's/^endTime .*/endTime 0.002;/' system/controlDict )
expect script_runs_after_read "and then ran 1 step(s) of its own before the coupling" \
  bash -c "cd '$work/runs_after_read/CFD' && bash '$common/resume-case.sh' . && bash '$common/run-app.sh' --resume 1 cpmFoam; \
           rc=\$?; cat log.cpmFoam; exit \$rc"

expect script_ignores_restart "must read" \
  bash -c "bash '$common/resume-case.sh' . && sed -i 's/^endTime .*/endTime 0.003;/' system/controlDict \
           && bash '$common/run-app.sh' --resume 1 cpmFoam"
rm -f restart/0.002.complete
expect half_written_pair "0.002.complete\" does not exist: that time has no complete restart pair" \
  bash -c "sed -i 's/^startTime .*/startTime 0.002;/' system/controlDict && bash '$common/run-app.sh' --resume 1 cpmFoam"
rm -rf restart
expect nothing_to_resume "has no complete restart pair" bash "$common/resume-case.sh" .
mkdir -p processor0 processor1
expect wrong_rank_count "resume it on as many ranks (--np 2), not 1" bash "$common/run-app.sh" --resume 1 cpmFoam
exit $failed
