#!/usr/bin/env bash
# The README's main job: install what is missing, build, run a case.
#   scripts/run-main.sh [CASE] [extra arguments for the case's Allrun]
# CASE is a folder of cases/ (default: the main case). The run happens in a
# fresh copy, out/CASE/ (override with CFDCPM_OUT); results and logs stay there.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=${CFDCPM_BUILD_DIR:-$root/build}
case_name=${1:-goldschmidt}
[ $# -gt 0 ] && shift
src=$root/cases/$case_name
if [ ! -x "$src/Allrun" ]; then
  echo "run-main.sh: no case '$case_name' (valid: $(cd "$root/cases" && ls -d */ | tr -d / | tr '\n' ' '))" >&2
  exit 2
fi
bash "$root/scripts/setup-deps.sh"
bash "$root/scripts/build.sh"

out=${CFDCPM_OUT:-$root/out}/$case_name
if [ -e "$out" ]; then
  old="$out.$(date +%Y%m%d-%H%M%S)"
  echo "run-main.sh: keeping the previous run as $old"
  mv "$out" "$old"
fi
mkdir -p "$(dirname "$out")"
cp -r "$src" "$out"
export PATH="$build/bin:$PATH" WM_PROJECT_DIR=${WM_PROJECT_DIR:-/usr/share/openfoam} CFDCPM_CASES_COMMON=$root/cases/common
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
echo "run-main.sh: running $case_name in $out"
cd "$out"
./Allrun "$@"
echo "run-main.sh: done; results in $out"
