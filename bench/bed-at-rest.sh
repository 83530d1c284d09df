#!/usr/bin/env bash
# A settled bed under each pressure-correction limiter (issue 4, point 5b).
#   bench/bed-at-rest.sh [SECONDS]     (simulated seconds of each rest run, default 1)
# Pours and settles tests/inputs/in.pour's 6192 beads once (dt = 1e-4, default
# options, until the mean height changes by less than 10 um in each of two
# successive 0.5 s), then runs the settled bed for SECONDS under each limiter
# at dt = 1e-4, and under absolute (the default) and projected at dt = 5e-5
# and 2e-4 (the Table 3 step, used by cases/goldschmidt), and at 2e-4 the
# default limiter with `statistics_velocity full` and with the viscous
# options of docs/model.md section 7b (the options column). Prints the
# largest and the time average of the mean particle speed (every 100 steps,
# without the first row, the settled state itself),
# the mean displacement and the drop of the mean height over the run, and
# plots the mean speed against time (out/bench-bed-at-rest/bed-at-rest.png).
# Work files in out/bench-bed-at-rest/.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
seconds=${1:-1}
bash "$root/scripts/build.sh" > /dev/null
liggghts=${CFDCPM_BUILD_DIR:-$root/build}/bin/liggghts
work=$root/out/bench-bed-at-rest
rm -rf "$work"; mkdir -p "$work"; cd "$work"

fail() { echo "bed-at-rest.sh: the $1 run failed:"; tail -n 20 "$2"; exit 1; }
echo "pouring and settling the bed (5-7.5 s simulated, about 1.5 min) ..."
"$liggghts" -in "$root/tests/inputs/in.pour" -var stress ss -var pour 20000 -var rest 0 -echo none \
  -log log.settle > screen.settle 2>&1 || fail settle screen.settle
[ -f settled.restart ] || { echo "bed-at-rest.sh: the bed did not settle:"
                            grep "bed NOT settled" log.settle || tail -n 20 screen.settle; exit 1; }
grep "^in.pour: bed settled at step" log.settle

printf '%-10s %-9s %8s %14s %15s %12s %12s %8s\n' limiter options dt max_vmean_m/s mean_vmean_m/s dmean_mm dz_mean_mm wall_s
# the options column: "-" the defaults, "full" statistics_velocity full,
# "viscous" the model issue's viscous choices (docs/model.md section 7b)
declare -A option_keywords=([-]="" [full]="statistics_velocity full"
                            [viscous]="statistics_velocity full viscous_limit stick viscous_wall zero viscous_cap 0")
run() {   # limiter dt [options]
  local options=${3:--} tag=$1_$2${3:+_$3} steps start end
  steps=$(awk -v t="$seconds" -v dt="$2" 'BEGIN { printf "%d", t / dt + 0.5 }')
  start=$(date +%s.%N)
  "$liggghts" -in "$root/bench/bed-at-rest/in.rest" -var limiter "$1" -var dt "$2" -var steps "$steps" \
    -var options "${option_keywords[$options]}" -echo none -log "log.$tag" > "screen.$tag" 2>&1 || fail "$tag" "screen.$tag"
  end=$(date +%s.%N)
  python3 - "log.$tag" "$1" "$2" "$start" "$end" "$root/tests/integration" "$options" <<'PY'
import sys
sys.path.insert(0, sys.argv[6])
from cpm_logs import thermo_rows
rows = thermo_rows(sys.argv[1])
v = [r["vmean"] for r in rows[1:]]   # the first row is the restart's state
print(f"{sys.argv[2]:<10} {sys.argv[7]:<9} {sys.argv[3]:>8} {max(v):14.3e} {sum(v) / len(v):15.3e} "
      f"{1e3 * rows[-1]['dmean']:12.3f} {1e3 * (rows[0]['zmean'] - rows[-1]['zmean']):12.3f} "
      f"{float(sys.argv[5]) - float(sys.argv[4]):8.1f}")
PY
}
for limiter in absolute relative projected approach; do run "$limiter" 1e-4; done
for dt in 5e-5 2e-4; do run absolute "$dt"; run projected "$dt"; done
run absolute 2e-4 full; run absolute 2e-4 viscous
py=/usr/bin/python3
[ -x "$py" ] || py=python3
"$py" "$root/bench/bed-at-rest/plot.py" "$work" || echo "bed-at-rest.sh: no plot (needs python3-numpy and python3-matplotlib)"
echo "(logs in $work; the default is absolute: issue 4 asks for a mean speed below 1e-3 m/s)"
