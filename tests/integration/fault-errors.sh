#!/usr/bin/env bash
# Faults stop a coupled run with a message that names them (issue 12):
#   fault-errors.sh BIN_DIR WORK
# 1. the gas diverges (an inlet velocity of 1e200 overflows): OpenFOAM's
#    floating-point trap stops it in the gas solver, and cpmFault's report
#    names the rank, time and phase before the stack trace;
# 2. a particle velocity of Inf set by the script: the same trap, in the
#    LIGGGHTS script at start-up;
# With the trap off (FOAM_SIGFPE=false), the coupling's own checks:
# 3. DEM mode: the coupling's particle check names the rank and the atom;
# 4. CPM mode: fix cpm's cell-sum check stops LIGGGHTS, and cpmFoam's output
#    repeats LIGGGHTS' message;
# and before the first step:
# 5. an output folder that cannot be written (CFD/restart is a file);
# 6. a disk without room for the run's writes.
set -uo pipefail
bin=$(cd "$1" && pwd); work=$2
here=$(cd "$(dirname "$0")" && pwd)
cases=$(cd "$here/../../cases/tests" && pwd)
failed=0
# expect NAME MESSAGE [ENV=V] -- KEY=VALUE...: the settling case fails with MESSAGE in log.cpmFoam
expect() {
  local name=$1 message=$2; shift 2
  local envs=()
  while [ "$1" != -- ]; do envs+=("$1"); shift; done; shift
  if env "${envs[@]}" bash "$here/run-coupled-case.sh" "$bin" "$cases/settling" "$work/$name" 1 endTime=0.01 "$@" \
       > "$work/$name.out" 2>&1; then
    echo "FAILED $name: the run did not stop"; failed=1; return
  fi
  if grep -qF -- "$message" "$work/$name/CFD/log.cpmFoam"; then echo "ok $name"
  else echo "FAILED $name: missing message: $message"; tail -n 20 "$work/$name/CFD/log.cpmFoam"; failed=1; fi
}
rm -rf "$work"; mkdir -p "$work"
expect gas_diverges "on rank 0, time step to t = 0.0005 s, particle step 0, in the gas solver" -- inletVelocity=1e200
expect particle_inf_script "floating-point exception (a NaN or Inf was produced) on rank 0" -- \
  mode=dem "edit=DEM/in.liggghts_dem:\$a set atom 1 vz 1e400"
grep -q "in the start-up (the LIGGGHTS script)" "$work/particle_inf_script/CFD/log.cpmFoam" \
  || { echo "FAILED particle_inf_script: the phase is not named"; failed=1; }
expect particle_inf_dem "particle(s) with a non-finite position or velocity after particle step 1" FOAM_SIGFPE=false -- \
  mode=dem "edit=DEM/in.liggghts_dem:\$a set atom 1 vz 1e400"
grep -q "rank 0: atom 1 has position" "$work/particle_inf_dem/CFD/log.cpmFoam" \
  || { echo "FAILED particle_inf_dem: the atom is not named"; failed=1; }
ls -d "$work"/particle_inf_dem/CFD/0.* > /dev/null 2>&1 || { echo "FAILED particle_inf_dem: no fields written"; failed=1; }
ls "$work"/particle_inf_dem/CFD/restart/*.complete > /dev/null 2>&1 && { echo "FAILED particle_inf_dem: a restart pair"; failed=1; }
expect particle_inf_cpm "cpmFoam: LIGGGHTS stopped the run: ERROR: fix cpm: non-finite cell statistics" FOAM_SIGFPE=false -- \
  "edit=DEM/in.liggghts_cpm:\$a set atom 1 vz 1e400"
expect unwritable_folder "cannot write in" -- touch=CFD/restart
expect disk_full "MB free, and this run writes about" CFDCPM_TEST_FREE_BYTES=1000 --
exit $failed
