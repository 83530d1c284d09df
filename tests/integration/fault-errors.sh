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
# LIGGGHTS' own errors reach cpmFoam's output with the file that holds them
# (issue 23): one found while the script is read (fix print into a folder
# that does not exist: Error::one, on LIGGGHTS' screen only), one while it
# runs (a thermo column of no variable, at the first run's set-up), and one
# that the script's `log` command sends elsewhere (CFDEM's
# `log ../DEM/log.liggghts`);
# an error in a coupling step that runs with LIGGGHTS' output muted (the
# first after a write time), and a LIGGGHTS log that cannot be opened;
# 5. an output folder that cannot be written (CFD/restart is a file);
# 6. a disk without room for the run's writes.
set -uo pipefail
bin=$(cd "$1" && pwd); work=$2
. "$(dirname "$0")/lib-expect.sh"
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
expect print_missing_folder "LIGGGHTS stopped the run: ERROR on proc 0: Cannot open fix print file ../DEM/missing/velocity.txt" -- \
  mode=dem "edit=DEM/in.liggghts_dem:\$a fix pr all print 10 step file ../DEM/missing/velocity.txt"
grep -q "LIGGGHTS wrote it to its screen only" "$work/print_missing_folder/CFD/log.cpmFoam" \
  || { echo "FAILED print_missing_folder: where the error was is not said"; failed=1; }
expect error_at_first_run "LIGGGHTS stopped the run: ERROR: Could not find thermo custom variable name" -- \
  mode=dem "edit=DEM/in.liggghts_dem:\$a thermo_style custom step v_undefined"
expect error_in_other_log "LIGGGHTS stopped the run: ERROR: Unknown command: not_a_command" -- \
  mode=dem "edit=DEM/in.liggghts_dem:1i log ../DEM/log.liggghts" "edit=DEM/in.liggghts_dem:\$a not_a_command"
grep -q "also in .*/DEM/log.liggghts" "$work/error_in_other_log/CFD/log.cpmFoam" \
  || { echo "FAILED error_in_other_log: the log it is in is not named"; failed=1; }
# an error in a coupling step whose LIGGGHTS output is muted (the first
# after a write time: a division by 0 at step 105, after the restart pair
# of t = 0.005 s at step 100) reaches the output and LIGGGHTS' log
expect error_after_write "LIGGGHTS stopped the run: ERROR: Divide by 0 in variable formula" -- \
  mode=dem "edit=CFD/system/controlDict:s|^writeInterval .*|writeInterval 0.005;|" \
  'edit=DEM/in.liggghts_dem:$a variable bad equal 1/(step-105)' \
  'edit=DEM/in.liggghts_dem:$a fix pr all print 1 "${bad}" screen no'
grep -q "also in .*/CFD/log.liggghts" "$work/error_after_write/CFD/log.cpmFoam" \
  || { echo "FAILED error_after_write: the log it is in is not named"; failed=1; }
grep -q "^ERROR: Divide by 0 in variable formula" "$work/error_after_write/CFD/log.liggghts" \
  || { echo "FAILED error_after_write: LIGGGHTS' log lacks the ERROR line"; failed=1; }
ls "$work"/error_after_write/CFD/restart/*.complete > /dev/null 2>&1 \
  || { echo "FAILED error_after_write: no restart pair before the error (the step was not a muted one)"; failed=1; }
# LIGGGHTS opens its log before it has a screen: a log it cannot open
expect log_not_openable "LIGGGHTS cannot open its log" -- mode=dem mkdir=CFD/log.liggghts
expect unwritable_folder "cannot write in" -- touch=CFD/restart
expect disk_full "MB free, and this run writes about" CFDCPM_TEST_FREE_BYTES=1000 --
exit $failed
