#!/usr/bin/env bash
# fix cpm's halo exchange (docs/parallel.md) against rank count and grid
# size: the dry bed of bench/speed/in.dry-bed split across the width y (the
# cells 5 x 10 x 10 mm, the bed 0.226 m deep under a column of 0.45 m or
# 4.5 m), up to 1,012,500 cells. Prints a table per run: each rank's window
# and memory, the most bytes and messages one rank sends per step, what
# the whole-grid reduction it replaced reduced on every rank, and the time
# per step (oversubscribed beyond the cores: time only, the rest is exact).
#   bench/halo.sh [RANKS...]      (default: 1 2 4)
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=${CFDCPM_BUILD_DIR:-$root/build}
bash "$root/scripts/build.sh" > /dev/null
liggghts=$build/bin/liggghts
ranks=("$@"); [ ${#ranks[@]} -gt 0 ] || ranks=(1 2 4)
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
work=$(mktemp -d); trap 'rm -rf "$work"' EXIT
printf '%9s %9s %5s %15s %17s %14s %8s %16s %11s\n' cells particles ranks "window cells" "memory/rank MiB" \
  "halo B/step" messages "reduction B/rank" "ms/step"
for grid in "15 45 0.45" "150 450 4.5" "750 450 4.5"; do
  read -r ny nz zhi <<< "$grid"
  for np in "${ranks[@]}"; do
    log=$work/log.$ny.$np
    ( cd "$work" && mpirun -np "$np" --oversubscribe -x OMPI_ALLOW_RUN_AS_ROOT -x OMPI_ALLOW_RUN_AS_ROOT_CONFIRM \
        "$liggghts" -in "$root/bench/speed/in.dry-bed" -echo none -log "$log" -screen none \
        -var ny "$ny" -var nz "$nz" -var zhi "$zhi" -var warmup 5 -var steps 20 ) ||
      { echo "bench/halo.sh: the run ny=$ny np=$np failed:"; tail -n 20 "$log"; exit 1; }
    /usr/bin/python3 - "$log" "$np" <<'PY'
import re, sys
log, np = sys.argv[1], int(sys.argv[2])
text = open(log, errors="replace").read()
cells = int(re.search(r"of the grid's (\d+) cells", text).group(1))
particles = int(re.findall(r"Loop time of [0-9.eE+-]+ on \d+ procs.* for (\d+) steps with (\d+) atoms", text)[-1][1])
loop = re.findall(r"Loop time of ([0-9.eE+-]+) on \d+ procs.* for (\d+) steps", text)[-1]
ms = 1e3 * float(loop[0]) / int(loop[1])
m = re.search(r"memory per rank ([0-9.]+) to ([0-9.]+) MiB, windows of (\d+) to (\d+)", text)
if m:
    window, memory = f"{m.group(3)}-{m.group(4)}", f"{m.group(1)}-{m.group(2)}"
else:
    window = str(cells)
    memory = re.search(r"fix cpm: memory ([0-9.]+) MiB on rank 0", text).group(1)
h = re.findall(r"halo exchange over \d+ steps: per step at most (\d+) bytes and ([0-9.]+) messages", text)
halo, messages = (h[-1][0], h[-1][1]) if h else ("0", "0")
reduction = 0 if np == 1 else 29 * 8 * cells   # cpm::kCellSumStride (29) doubles per cell, on every rank
print(f"{cells:9d} {particles:9d} {np:5d} {window:>15s} {memory:>17s} {halo:>14s} {messages:>8s} {reduction:16d} {ms:11.2f}")
PY
  done
done
