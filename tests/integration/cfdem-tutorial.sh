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
#    has written DEM/post/restart/liggghts.restartCFDEM at the end.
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
exit $failed
