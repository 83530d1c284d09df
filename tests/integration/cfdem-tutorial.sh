#!/usr/bin/env bash
# A CFDEM user's tutorial, laid out as CFDEMcoupling lays out its
# cfdemSolverPiso tutorials, runs with only the mesh edit (issue 23;
# cases/tests/cfdemTutorial, docs/cfdem-keywords.md):
#   cfdem-tutorial.sh BIN_DIR WORK [NP]
# 1. DEM/in.liggghts_init runs in DEM/ (CFDEM's first step) and writes the
#    settled bed's restart;
# 2. cpmFoam runs the case on NP ranks (default 2: the decomposeParDict's
#    simple n ( 1 2 1 ), in CFDEM's spacing, and the script's own
#    `processors 1 2 1`), reading regex-keyed Props, 0/rho, a force list
#    with Archimedes and fieldStore, and constant/liggghtsCommands;
# 3. LIGGGHTS' log is where the script's `log` sends it, and writeLiggghts
#    has written DEM/post/restart/liggghts.restartCFDEM at the end;
# 4. CFDEM's way to go on: a second run, started by hand as CFDEM's users
#    do (mpirun ... cpmFoam -parallel on the same processor folders), with
#    controlDict's startTime at the first run's end and a script that
#    reads writeLiggghts' file, runs from 0.4 s to 0.5 s with every
#    particle, LIGGGHTS' step count going on from the first run's.
set -euo pipefail
bin=$(cd "$1" && pwd); work=$2; np=${3:-2}
here=$(cd "$(dirname "$0")" && pwd)
common=$(cd "$here/../../cases/common" && pwd)
rm -rf "$work"; mkdir -p "$work"
cp -r "$here/../../cases/tests/cfdemTutorial/." "$work/"
bash "$common/prepare-case.sh" "$work"
export PATH="$bin:$PATH" WM_PROJECT_DIR=${WM_PROJECT_DIR:-/usr/share/openfoam}
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
( cd "$work/DEM" && liggghts -in in.liggghts_init -log log.liggghts_init -screen none ) \
  || { echo "FAILED: in.liggghts_init (see $work/DEM/log.liggghts_init)"; exit 1; }
cd "$work/CFD"
CFDCPM_MPIRUN_ARGS=--oversubscribe bash "$common/run-app.sh" "$np" cpmFoam \
  || { echo "FAILED: cpmFoam"; tail -n 40 log.cpmFoam; exit 1; }
failed=0
check() {   # what, command...
  local what=$1; shift
  if "$@" > /dev/null; then echo "ok $what"; else echo "FAILED $what"; failed=1; fi
}
check "the density from 0/rho" grep -q "Gas density rho 1000 kg/m^3 (0/rho, as CFDEM's solvers keep it)" log.cpmFoam
check "Archimedes on the particles" grep -q "Archimedes: -rho_f V_i g = V_i (-0 -0 9810) N/m^3" log.cpmFoam
check "fieldStore said" grep -q "forceModels fieldStore: no fields named" log.cpmFoam
check "debug said" grep -q "debug false: cpmFoam has no debug output" log.cpmFoam
check "the explicit forces" grep -q "explicit forces gradPForce, viscForce, Archimedes" log.cpmFoam
check "the regex-keyed twoWayMPIProps" grep -q 'script "../DEM/in.liggghts_run"' log.cpmFoam
check "the run's end" grep -q "^End" log.cpmFoam
check "LIGGGHTS' log where the script sends it" grep -q "^ *Step *Atoms" ../DEM/log.liggghts
check "writeLiggghts said" grep -q "writeLiggghts: .*DEM/post/restart/liggghts.restartCFDEM at t = 0.4 s" log.cpmFoam
check "writeLiggghts' file" test -s ../DEM/post/restart/liggghts.restartCFDEM
[ "$failed" = 0 ] || exit 1

last_step=$(awk '/^ *Step *Atoms/{table=1; next} table && $1 ~ /^[0-9]+$/{step=$1} /^Loop time/{table=0} END{print step}' ../DEM/log.liggghts)
mv log.cpmFoam log.cpmFoam.first; mv ../DEM/log.liggghts ../DEM/log.liggghts.first
sed 's|^read_restart .*|read_restart    ../DEM/post/restart/liggghts.restartCFDEM|' ../DEM/in.liggghts_run > ../DEM/in.liggghts_resume
sed -i 's|liggghtsPath .*|liggghtsPath "../DEM/in.liggghts_resume";|' constant/couplingProperties
foamDictionary -entry startTime -set 0.4 system/controlDict > /dev/null
foamDictionary -entry endTime -set 0.5 system/controlDict > /dev/null
if [ "$np" -gt 1 ]; then
  mpirun -np "$np" --oversubscribe -x WM_PROJECT_DIR cpmFoam -parallel > log.cpmFoam 2>&1 || failed=1
else
  cpmFoam > log.cpmFoam 2>&1 || failed=1
fi
[ "$failed" = 0 ] || { echo "FAILED: the second run"; tail -n 30 log.cpmFoam; exit 1; }
check "the second run reads writeLiggghts' file" grep -q "running .*in.liggghts_resume" log.cpmFoam
check "the second run ends at 0.5 s" grep -q "cpmFoam: t = 0.5 s, 100 coupling steps" log.cpmFoam
check "every particle goes on" grep -q "particles 1000 (lost 0, outside the mesh 0)" log.cpmFoam
first_step=$(awk '/^ *Step *Atoms/{getline; print $1; exit}' ../DEM/log.liggghts)
check "LIGGGHTS' steps go on from $last_step (the second run starts at $first_step)" test "${first_step:-0}" -ge "${last_step:-1}"
exit $failed
