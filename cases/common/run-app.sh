#!/usr/bin/env bash
# Meshes a case and runs an application on it, serial or on NP MPI ranks.
#   cases/common/run-app.sh NP APP [ARGS...]      (run in the case's CFD/)
# blockMesh; for NP > 1 sets numberOfSubdomains and the split count (the one
# entry of `n (a b c)` that is not 1) in system/decomposeParDict, runs
# decomposePar and then `mpirun -np NP APP -parallel`. Output goes to
# log.blockMesh, log.decomposePar and log.<APP name>; the exit status is APP's.
# CFDCPM_MPIRUN_ARGS adds mpirun options (the tests use --oversubscribe).
set -euo pipefail
np=$1; app=$2; shift 2
log=log.$(basename "$app")
export WM_PROJECT_DIR=${WM_PROJECT_DIR:-/usr/share/openfoam}
blockMesh > log.blockMesh 2>&1 || { tail -n 20 log.blockMesh; exit 1; }
if [ "$np" -gt 1 ]; then
  sed -i "s/^numberOfSubdomains .*/numberOfSubdomains $np;/; s/n (1 1 [0-9]*)/n (1 1 $np)/; s/n (1 [0-9]* 1)/n (1 $np 1)/" \
    system/decomposeParDict
  decomposePar -force > log.decomposePar 2>&1 || { tail -n 20 log.decomposePar; exit 1; }
  pass=(-x WM_PROJECT_DIR)   # the environment the ranks need, where it is set
  for v in OMPI_ALLOW_RUN_AS_ROOT OMPI_ALLOW_RUN_AS_ROOT_CONFIRM; do [ -n "${!v:-}" ] && pass+=(-x "$v"); done
  # shellcheck disable=SC2086
  mpirun -np "$np" ${CFDCPM_MPIRUN_ARGS:-} "${pass[@]}" "$app" -parallel "$@" > "$log" 2>&1
else
  "$app" "$@" > "$log" 2>&1
fi
