#!/usr/bin/env bash
# Makes a cpmFoam case ready to resume from its newest complete restart pair
# (docs/cpmFoam.md, "Restart") and prints that time.
#   cases/common/resume-case.sh CFD_DIR
#   cases/common/resume-case.sh --newest CFD_DIR   (only prints that time)
# A pair is complete when CFD/restart/<t>.complete exists (cpmFoam writes it
# last), with restart/<t>.liggghts and the gas fields' time folder <t> (or
# processorN/<t> for every N). Whatever a stopped run wrote after that time
# (time folders, restart files, half-written .part files) is removed: the
# resumed run writes it again. system/controlDict gets startFrom startTime
# and startTime <t>.
set -euo pipefail
only_print=0
[ "${1:-}" = --newest ] && { only_print=1; shift; }
cfd=$1
cd "$cfd"
later() { awk -v a="$1" -v b="$2" 'BEGIN { exit !(a + 0 > b + 0) }'; }
procs=(processor*)
[ -d "${procs[0]}" ] || procs=()
best=""
for marker in restart/*.complete; do
  [ -e "$marker" ] || continue
  t=${marker#restart/}; t=${t%.complete}
  [ -f "restart/$t.liggghts" ] || continue
  if [ ${#procs[@]} -gt 0 ]; then
    whole=1; for p in "${procs[@]}"; do [ -d "$p/$t" ] || whole=0; done
  else
    whole=0; [ -d "$t" ] && whole=1
  fi
  [ "$whole" = 1 ] || continue
  if [ -z "$best" ] || later "$t" "$best"; then best=$t; fi
done
if [ -z "$best" ]; then
  echo "resume-case.sh: $cfd has no complete restart pair (restart/<t>.complete with restart/<t>.liggghts and" \
       "the time folder <t>): nothing to resume; start a new run instead" >&2
  exit 1
fi
if [ "$only_print" = 1 ]; then echo "$best"; exit 0; fi
for d in [0-9]* processor*/[0-9]*; do
  [ -d "$d" ] || continue
  t=$(basename "$d")
  [[ "$t" =~ ^[0-9.eE+-]+$ ]] && later "$t" "$best" && rm -rf "$d"
done
for f in restart/*; do
  [ -e "$f" ] || continue
  case "$f" in *.part) rm -f "$f"; continue ;; esac
  t=${f#restart/}; t=${t%.*}
  later "$t" "$best" && rm -f "$f"
done
sed -i "s/^startFrom .*/startFrom       startTime;/; s/^startTime .*/startTime       $best;/" system/controlDict
echo "$best"
