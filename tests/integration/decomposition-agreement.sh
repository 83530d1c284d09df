#!/usr/bin/env bash
# Runs a fix cpm LIGGGHTS input on 1 rank and on each of the given
# decompositions, and compares the cell fields after STEPS steps
# (docs/parallel.md: each rank's window and its halo exchange).
#   decomposition-agreement.sh LIGGGHTS INPUT WORKDIR STEPS RTOL NP:PXxPYxPZ... [-- -var NAME VALUE ...]
# The input takes -var steps, vtk, px, py, pz (tests/inputs/in.mpi_bed).
# Prints one line per decomposition with the largest relative difference.
# With EXPECT=TEXT in the environment, each decomposition's screen output
# must hold TEXT (e.g. that a window grew).
set -euo pipefail
liggghts=$1; input=$2; work=$3; steps=$4; rtol=$5; shift 5
specs=()
while [ $# -gt 0 ] && [ "$1" != "--" ]; do specs+=("$1"); shift; done
[ "${1:-}" = "--" ] && shift
extra=("$@")
here=$(cd "$(dirname "$0")" && pwd)
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
rm -rf "$work"; mkdir -p "$work"
run() {   # NP PX PY PZ DIR
  mkdir -p "$work/$5"
  ( cd "$work/$5" &&
    mpirun -np "$1" --oversubscribe -x OMPI_ALLOW_RUN_AS_ROOT -x OMPI_ALLOW_RUN_AS_ROOT_CONFIRM \
      "$liggghts" -in "$input" -echo none -var steps "$steps" -var vtk "$steps" \
      -var px "$2" -var py "$3" -var pz "$4" "${extra[@]}" > screen.txt 2>&1 ) || {
    echo "decomposition-agreement.sh: the run $5 failed:"; tail -n 30 "$work/$5/screen.txt"; exit 1; }
}
run 1 1 1 1 np1
failed=0
for spec in "${specs[@]}"; do
  np=${spec%%:*}; grid=${spec#*:}
  IFS=x read -r px py pz <<< "$grid"
  dir="np$np-$grid"
  run "$np" "$px" "$py" "$pz" "$dir"
  result=$(cd "$work" && python3 "$here/compare_runs.py" vtk "np1/cells_$steps.vtk" "$dir/cells_$steps.vtk" --rtol "$rtol" 2>&1 | tail -n 1) || failed=1
  printf '%-14s %s\n' "$dir" "$result"
  if [ -n "${EXPECT:-}" ] && ! grep -qF "$EXPECT" "$work/$dir/screen.txt"; then
    echo "decomposition-agreement.sh: $dir: '$EXPECT' is not in its output"; failed=1
  fi
done
exit $failed
