#!/usr/bin/env bash
# Meshes a case and runs an application on it, serial or on NP MPI ranks.
#   cases/common/run-app.sh [--resume] NP APP [ARGS...]   (run in the case's CFD/)
# blockMesh; for NP > 1 sets numberOfSubdomains and the split count (the one
# entry of `n (a b c)` that is not 1) in system/decomposeParDict, runs
# decomposePar and then `mpirun -np NP APP -parallel`. Output goes to
# log.blockMesh, log.decomposePar and log.<APP name>; the exit status is APP's.
# --resume (a case that resume-case.sh has prepared): no meshing or
# decomposition, the mesh and processor folders are the stopped run's, and
# the log is appended to. SIGTERM or SIGUSR1 (a batch system's time limit)
# reaches the application as SIGUSR1: cpmFoam writes a restart pair and stops
# (docs/cpmFoam.md, "Restart").
# CFDCPM_MPIRUN_ARGS adds mpirun options (the tests use --oversubscribe).
set -euo pipefail
resume=0
[ "${1:-}" = --resume ] && { resume=1; shift; }
np=$1; app=$2; shift 2
log=log.$(basename "$app")
export WM_PROJECT_DIR=${WM_PROJECT_DIR:-/usr/share/openfoam}
if [ "$resume" = 1 ]; then
  have=$(find . -maxdepth 1 -type d -name 'processor[0-9]*' | wc -l)
  want=$np; [ "$np" -eq 1 ] && want=0
  if [ "$have" -ne "$want" ]; then
    echo "run-app.sh: the stopped run was decomposed into $have processor folder(s); resume it on as many ranks" \
         "(--np $([ "$have" -gt 0 ] && echo "$have" || echo 1)), not $np" >&2
    exit 1
  fi
  echo "=== resumed $(date -u '+%Y-%m-%d %H:%M:%S UTC') ===" >> "$log"
else
  blockMesh > log.blockMesh 2>&1 || { tail -n 20 log.blockMesh; exit 1; }
  : > "$log"
fi
if [ "$np" -gt 1 ] && [ "$resume" = 0 ]; then
  sed -i "s/^numberOfSubdomains .*/numberOfSubdomains $np;/; s/n (1 1 [0-9]*)/n (1 1 $np)/; s/n (1 [0-9]* 1)/n (1 $np 1)/" \
    system/decomposeParDict
  decomposePar -force > log.decomposePar 2>&1 || { tail -n 20 log.decomposePar; exit 1; }
fi
pass=(-x WM_PROJECT_DIR)   # the environment the ranks need, where it is set
for v in OMPI_ALLOW_RUN_AS_ROOT OMPI_ALLOW_RUN_AS_ROOT_CONFIRM; do [ -n "${!v:-}" ] && pass+=(-x "$v"); done
# The application runs in the background, so that this script can pass a
# SIGTERM or SIGUSR1 on as SIGUSR1 (the controlDicts' stopAtWriteNowSignal:
# mpirun kills its ranks on SIGTERM but forwards SIGUSR1) and wait for the
# run to write its restart pair and stop.
child=""
trap '[ -n "$child" ] && kill -USR1 "$child" 2>/dev/null' TERM USR1
if [ "$np" -gt 1 ]; then
  # shellcheck disable=SC2086
  mpirun -np "$np" ${CFDCPM_MPIRUN_ARGS:-} "${pass[@]}" "$app" -parallel "$@" >> "$log" 2>&1 &
else
  "$app" "$@" >> "$log" 2>&1 &
fi
child=$!
while :; do   # a trapped signal ends wait early: wait again while the run writes and stops
  status=0
  wait "$child" || status=$?
  kill -0 "$child" 2>/dev/null || break
done
exit "$status"
