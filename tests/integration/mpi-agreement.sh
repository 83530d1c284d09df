#!/usr/bin/env bash
# Runs a LIGGGHTS input on 1 and on 2 MPI ranks and compares the results.
#   mpi-agreement.sh LIGGGHTS INPUT WORKDIR STEPS VTK_EVERY -- COMPARE_ARGS...
# COMPARE_ARGS go to compare_runs.py with the placeholders np1/ and np2/
# standing for the two run folders, e.g.
#   ... 10 10 -- vtk np1/cells_10.vtk np2/cells_10.vtk --rtol 1e-10
set -euo pipefail
liggghts=$1; input=$2; work=$3; steps=$4; vtk=$5; shift 5
[ "${1:-}" = "--" ] && shift
here=$(cd "$(dirname "$0")" && pwd)
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
rm -rf "$work"; mkdir -p "$work"
for np in 1 2; do
  mkdir -p "$work/np$np"
  ( cd "$work/np$np" &&
    mpirun -np $np --oversubscribe -x OMPI_ALLOW_RUN_AS_ROOT -x OMPI_ALLOW_RUN_AS_ROOT_CONFIRM \
      "$liggghts" -in "$input" -echo none -var steps "$steps" -var vtk "$vtk" > screen.txt 2>&1 ) || {
    echo "mpi-agreement.sh: the np=$np run failed:"; tail -n 30 "$work/np$np/screen.txt"; exit 1; }
done
cd "$work"
args=()
for a in "$@"; do args+=("$a"); done
python3 "$here/compare_runs.py" "${args[@]}"
