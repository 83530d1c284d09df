#!/usr/bin/env bash
# Cost of fix cpm's cell-sum exchange (one MPI_Allreduce per step) against the
# number of ranks and the grid size. Prints a table (microseconds per call).
#   bench/run-mpi-cell-sum-bench.sh [MAX_RANKS]    (default: the core count)
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=${CFDCPM_BUILD_DIR:-$root/build}
bash "$root/scripts/build.sh" > /dev/null
exe=$build/bench/mpi_cell_sum_bench
max=${1:-$(nproc)}
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
printf '%5s %10s %10s %12s %12s\n' ranks grid bytes median_us p90_us
for grid in "3 15 45" "4 16 80" "20 100 300"; do
  for ((np = 1; np <= max; np *= 2)); do
    mpirun -np "$np" --oversubscribe -x OMPI_ALLOW_RUN_AS_ROOT -x OMPI_ALLOW_RUN_AS_ROOT_CONFIRM \
      "$exe" $grid 500
  done
done
