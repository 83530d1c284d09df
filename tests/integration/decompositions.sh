#!/usr/bin/env bash
# The fixed packed bed (cases/tests/packedBed) on 1-4 ranks and several
# decompositions gives the same pressure drop (issue 12): splits in z, in y,
# in both, 3 ranks (20 cells in z split 7/7/6), scotch; and a LIGGGHTS script
# whose processor grid is not the gas's is stopped with both named.
#   decompositions.sh BIN_DIR WORK [RTOL]
set -uo pipefail
bin=$(cd "$1" && pwd); work=$2; rtol=${3:-1e-6}
here=$(cd "$(dirname "$0")" && pwd)
cases=$(cd "$here/../../cases/tests" && pwd)
rm -rf "$work"; mkdir -p "$work"
failed=0
run() {   # run NAME NP [SPEC] [KEY=VALUE...]
  local name=$1 np=$2 spec=$3; shift 3
  # the linear solvers to 1e-12 (their default 1e-6 leaves 1e-5 between decompositions)
  bash "$here/run-coupled-case.sh" "$bin" "$cases/packedBed" "$work/$name" "$np" inletVelocity=0.05 \
    "edit=CFD/system/fvSolution:s/tolerance .*;/tolerance 1e-12;/" "edit=CFD/system/fvSolution:s/relTol .*;/relTol 0;/" \
    ${spec:+decompose=$spec} "$@" > "$work/$name.out" 2>&1
}
last_dp() { grep -v '^#' "$work/$1/CFD/postProcessing/pressureDrop.dat" | tail -n 1 | cut -d' ' -f2; }
run np1 1 "" || { echo "FAILED np1"; tail -n 20 "$work/np1.out"; exit 1; }
ref=$(last_dp np1)
printf "%-14s %-16s %s\n" "run" "pressure drop" "relative to np 1"
printf "%-14s %-16s\n" np1 "$ref"
for spec in "2 simple:1x1x2" "2 simple:1x2x1" "3 simple:1x1x3" "4 simple:1x2x2" "4 simple:2x2x1" "3 scotch"; do
  np=${spec%% *}; how=${spec#* }; name="np${np}_${how/:/_}"
  if ! run "$name" "$np" "$how"; then echo "FAILED $name"; tail -n 20 "$work/$name.out"; failed=1; continue; fi
  dp=$(last_dp "$name")
  rel=$(awk -v a="$dp" -v b="$ref" 'BEGIN { d = (a - b) / b; printf "%.2e", d < 0 ? -d : d }')
  printf "%-14s %-16s %s\n" "$name" "$dp" "$rel"
  awk -v r="$rel" -v t="$rtol" 'BEGIN { exit !(r + 0 <= t + 0) }' || { echo "FAILED $name: $rel > $rtol"; failed=1; }
done
# a script with its own processor grid: stopped, both grids named
name=mismatch
if run "$name" 2 simple:1x2x1 "edit=DEM/in.liggghts_fixed:s/^processors .*/processors 1 1 */"; then
  echo "FAILED mismatch: the run went on"; failed=1
elif grep -qF "LIGGGHTS' processor grid is 1 1 2 but system/decomposeParDict splits the gas simple n (1 2 1)" \
       "$work/$name/CFD/log.cpmFoam"; then
  echo "ok mismatch"
else
  echo "FAILED mismatch: no message"; tail -n 20 "$work/$name/CFD/log.cpmFoam"; failed=1
fi
exit $failed
