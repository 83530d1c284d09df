#!/usr/bin/env bash
# Granular column collapse, CPM vs DEM from the same input (issue 4 A/B).
#   bench/column-collapse.sh [SIMTIME]      (simulated seconds, default 0.5)
# Builds what is missing, runs both modes one after the other on one core in
# out/bench-column-collapse/, and prints runout, final height and wall-clock
# time per simulated second for each.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
simtime=${1:-0.5}
bash "$root/scripts/build.sh" > /dev/null
liggghts=${CFDCPM_BUILD_DIR:-$root/build}/bin/liggghts
work=$root/out/bench-column-collapse
rm -rf "$work"; mkdir -p "$work"; cd "$work"
input=$root/bench/column-collapse/in.column
printf '%-5s %10s %8s %11s %12s %10s %14s\n' mode dt steps runout_m height_m wall_s wall_s/sim_s
for mode in cpm dem; do
  start=$(date +%s.%N)
  "$liggghts" -in "$input" -var mode "$mode" -var simtime "$simtime" -echo none -log "log.$mode" > "screen.$mode" 2>&1 \
    || { echo "column-collapse.sh: the $mode run failed:"; tail -n 20 "screen.$mode"; exit 1; }
  end=$(date +%s.%N)
  read -r _ runout height _ < <(python3 "$root/bench/column-collapse/analyse.py" "final_$mode.dump")
  read -r dt steps < <(awk '/^column-collapse: mode/ {print $5, $7; exit}' "screen.$mode")
  awk -v m="$mode" -v dt="$dt" -v n="$steps" -v r="$runout" -v h="$height" -v s="$start" -v e="$end" -v T="$simtime" \
    'BEGIN { w = e - s; printf "%-5s %10s %8s %11s %12s %10.1f %14.1f\n", m, dt, n, r, h, w, w / T }'
done
echo "(logs and final dumps in $work)"
