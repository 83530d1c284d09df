#!/usr/bin/env bash
# The NETL case (cases/netl: Table 4, 95,000 particles, 4 x 16 x 80 cells)
# in CPM mode on 1, 2 and 4 ranks, one run after the other, each from the
# start to T1 and timed over T0-T1 from log.cpmFoam (validation/netl.py);
# 4 ranks are oversubscribed on a 2-core machine. Prints one table.
#   bench/netl-ranks.sh [--window T0 T1] [RANKS...]     (default 0.02 0.1; 1 2 4)
# Runs go to out/bench-netl-ranks/npN/.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=${CFDCPM_BUILD_DIR:-$root/build}
t0=0.02; t1=0.1
if [ "${1:-}" = --window ]; then t0=$2; t1=$3; shift 3; fi
ranks=("$@"); [ ${#ranks[@]} -gt 0 ] || ranks=(1 2 4)
bash "$root/scripts/build.sh" > /dev/null
py=/usr/bin/python3; [ -x "$py" ] || py=python3
out=$root/out/bench-netl-ranks
rm -rf "$out"; mkdir -p "$out"
export PATH="$build/bin:$PATH" CFDCPM_CASES_COMMON="$root/cases/common" CFDCPM_SCRIPTS="$root/scripts"
export CFDCPM_MPIRUN_ARGS=--oversubscribe
[ "$(id -u)" -ne 0 ] || export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
rows=()
for np in "${ranks[@]}"; do
  cp -r "$root/cases/netl" "$out/np$np"
  ( cd "$out/np$np" && ./Allrun cpm --end "$t1" --np "$np" ) > "$out/np$np.log" 2>&1 \
    || { tail -n 20 "$out/np$np.log"; echo "netl-ranks.sh: the run on $np rank(s) failed" >&2; exit 1; }
  wall=$("$py" "$root/validation/netl.py" "$out/np$np/CFD" --window "$t0" "$t1" -o "$out/np$np.json" \
         | sed -n 's/^ *\([0-9.]*\) s wall per simulated s.*/\1/p')
  rows+=("$np $wall")
done
echo "# bench/netl-ranks.sh --window $t0 $t1 ${ranks[*]} at commit $(git -C "$root" rev-parse --short HEAD) ($(date -u +%F), $(nproc) cores)"
printf '%6s %28s %14s\n' ranks "wall s per simulated s" "vs 1 rank"
base=""
for r in "${rows[@]}"; do
  set -- $r
  [ -n "$base" ] || base=$2
  printf '%6s %28s %14s\n' "$1" "$2" "$(awk -v a="$base" -v b="$2" 'BEGIN { printf "%.2fx", a / b }')"
done
