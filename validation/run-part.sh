#!/usr/bin/env bash
# One column of a validation comparison: a fresh copy of a case, run once.
#   validation/run-part.sh DIR SOURCE KIND [ARGS...]
#     DIR     the run folder to make (out/validation/<case>/runs/<part>)
#     SOURCE  the case folder to copy (cases/goldschmidt, or the MPPICFoam tutorial)
#     KIND    cpmfoam: SOURCE/Allrun ARGS (cpm|dem, --end, --stress, --cells, ...)
#             mppic:   OpenFOAM's MPPICFoam tutorial, ARGS = END WRITE_INTERVAL
#     OVERLAY (environment, optional) a folder whose files replace the copy's
#             (the quick bed: validation/cases/<name>/overlay)
# A folder with DONE from the same command is complete and is left alone
# (exit 0). A folder without it is an interrupted run, and one whose DONE
# records another command (another --end, --cells, --stress...) is another
# run: either is moved aside to DIR.incomplete.<date> or DIR.other.<date>,
# never deleted, and the part runs again from the start. DONE records the
# commit, the command, the machine and the wall time, for validation/reference/.
set -euo pipefail
dir=$1; src=$2; kind=$3; shift 3
wanted="command $kind $*"
if [ -f "$dir/DONE" ] && grep -qxF "$wanted" "$dir/DONE"; then
  echo "run-part: $dir is complete (DONE), not run again"
  exit 0
fi
if [ -e "$dir" ]; then
  if [ -f "$dir/DONE" ]; then
    aside="$dir.other.$(date +%Y%m%d-%H%M%S)"
    echo "run-part: $dir holds another run ($(grep '^command' "$dir/DONE")); moved to $aside"
  else
    aside="$dir.incomplete.$(date +%Y%m%d-%H%M%S)"
    echo "run-part: $dir holds an interrupted run; moved to $aside"
  fi
  mv "$dir" "$aside"
fi
[ -d "$src" ] || { echo "run-part: no case folder $src" >&2; exit 2; }
mkdir -p "$(dirname "$dir")"
cp -r "$src" "$dir"
chmod -R u+w "$dir"
if [ -n "${OVERLAY:-}" ]; then cp -r "$OVERLAY"/. "$dir"/; fi
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
commit=$(git -C "$root" rev-parse HEAD 2>/dev/null || echo unknown)
dirty=""
git -C "$root" diff --quiet HEAD 2>/dev/null || dirty=" (with uncommitted changes)"
start=$(date +%s)
cd "$dir"
case "$kind" in
  cpmfoam)
    ./Allrun "$@" > Allrun.log 2>&1 || { echo "run-part: $dir failed; last lines of $dir/Allrun.log:" >&2; tail -n 20 Allrun.log >&2; exit 1; }
    ;;
  mppic)
    end=$1; write=$2
    export WM_PROJECT_DIR=${WM_PROJECT_DIR:-/usr/share/openfoam}
    # unchanged apart from the end time and the write interval
    sed -i "s/^endTime .*/endTime         $end;/; s/^writeInterval .*/writeInterval   $write;/" system/controlDict
    grep -q "^endTime *$end;" system/controlDict || { echo "run-part: could not set endTime in $dir/system/controlDict" >&2; exit 1; }
    blockMesh > log.blockMesh 2>&1 || { tail -n 20 log.blockMesh >&2; exit 1; }
    MPPICFoam > log.MPPICFoam 2>&1 || { echo "run-part: MPPICFoam failed; last lines of $dir/log.MPPICFoam:" >&2; tail -n 20 log.MPPICFoam >&2; exit 1; }
    ;;
  *) echo "run-part: unknown kind '$kind' (cpmfoam or mppic)" >&2; exit 2 ;;
esac
end_s=$(date +%s)
{
  echo "commit $commit$dirty"
  echo "$wanted"
  echo "source $src"
  echo "machine $(uname -n), $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ *//')"
  echo "started $(date -u -d @"$start" +%Y-%m-%dT%H:%M:%SZ)"
  echo "wall_s $((end_s - start))"
} > DONE
echo "run-part: $dir done in $((end_s - start)) s"
