#!/usr/bin/env bash
# Runs a CFDEMcoupling tutorial with its own scripts (Allrun.sh and the
# par*run.sh it calls) on CFD-CPM (issue 29; docs/cfdem-keywords.md,
# "CFDEM's tutorials with their own scripts"):
#   scripts/run-cfdem-tutorial.sh TUTORIAL WORK
#     TUTORIAL  a tutorial folder of a CFDEMcoupling checkout, e.g.
#               CFDEMcoupling-PUBLIC/tutorials/cfdemSolverPiso/ErgunTestMPI
#               (git clone https://github.com/CFDEMproject/CFDEMcoupling-PUBLIC)
#     WORK      a new folder for the copy that runs (the checkout is not touched)
# CFDEM_SRC_DIR points at scripts/cfdem-env (CFDEM's functions, run with
# CFD-CPM's liggghts and cpmFoam as cfdemSolverPiso); the build's bin/ is
# on PATH. Tools the tutorial calls that are not here (octave, eog) say so
# and the script goes on, as it does in CFDEM.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
[ $# -eq 2 ] || { sed -n '2,14p' "$0" >&2; exit 2; }
src=$1; work=$2
[ -f "$src/Allrun.sh" ] || { echo "run-cfdem-tutorial.sh: $src/Allrun.sh not found: give a tutorial folder of a CFDEMcoupling checkout" >&2; exit 2; }
[ ! -e "$work" ] || { echo "run-cfdem-tutorial.sh: $work exists: give a new folder" >&2; exit 2; }
build=${CFDCPM_BUILD_DIR:-$root/build}
[ -x "$build/bin/cpmFoam" ] || { echo "run-cfdem-tutorial.sh: no $build/bin/cpmFoam: build first (scripts/build.sh)" >&2; exit 2; }
mkdir -p "$work" && cp -r "$src/." "$work/"
mkdir -p "$work/DEM/post/restart"   # CFDEM's tutorials keep them in git as empty folders
export CFDEM_SRC_DIR=$root/scripts/cfdem-env
export PATH="$root/scripts/cfdem-env/bin:$build/bin:$PATH" WM_PROJECT_DIR=${WM_PROJECT_DIR:-/usr/share/openfoam}
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
echo "run-cfdem-tutorial.sh: $(basename "$src") in $work, CFDEM_SRC_DIR=$CFDEM_SRC_DIR"
bash "$work/Allrun.sh"
