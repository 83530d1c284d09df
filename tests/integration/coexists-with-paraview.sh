#!/usr/bin/env bash
# The set-up's Debian packages and what OpenFOAM and LIGGGHTS users install
# (Debian's paraview, python3-paraview and liggghts) can stay installed
# together (issue 13; docs/build.md, "ParaView"):
#   1. apt can install both sets at once, removing none of either;
#   2. installing the users' set now (after our set-up) removes none of ours;
#   3. the build uses none of libvtk9-dev's files (whose python3-vtk9
#      conflicts with python3-paraview), but the cached headers.
# apt-get -s only simulates: nothing is installed or removed.
#   coexists-with-paraview.sh BUILD_DIR
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
build=$1
ours=$(bash "$root/scripts/setup-deps.sh" --list)
theirs="paraview python3-paraview liggghts"
fail() { echo "coexists-with-paraview: FAIL: $*"; exit 1; }

for p in $theirs; do
  if ! apt-cache policy "$p" | grep 'Candidate: [^(]' >/dev/null; then
    echo "coexists-with-paraview: SKIP: apt knows no candidate for $p (no package lists: apt-get update)"
    exit 77   # ctest's SKIP_RETURN_CODE
  fi
done
simulate() {   # prints apt's plan; fails if apt finds none
  apt-get -s -o Debug::NoLocking=1 install --no-install-recommends "$@" 2>&1
}
removed_of() {   # the packages of set $2 that plan $1 removes
  local plan=$1 set=$2 p
  for p in $(sed -n 's/^Remv \([^ :]*\).*/\1/p' <<<"$plan"); do
    if [[ " $set " == *" $p "* ]]; then echo "$p"; fi
  done
}

# shellcheck disable=SC2086
plan=$(simulate $ours $theirs) || { tail -n 15 <<<"$plan"; fail "apt cannot install the set-up's packages together with $theirs"; }
gone=$(removed_of "$plan" "$ours $theirs")
[ -z "$gone" ] || fail "installing both sets removes: $gone"
echo "1. the set-up's packages and $theirs install together (apt-get -s: nothing of either removed)"

# shellcheck disable=SC2086
plan=$(simulate $theirs) || { tail -n 15 <<<"$plan"; fail "apt cannot install $theirs on this machine"; }
gone=$(removed_of "$plan" "$ours")
[ -z "$gone" ] || fail "installing $theirs after the set-up removes the set-up's: $gone"
echo "2. installing $theirs now removes none of the set-up's packages"

# this build and the cached LIGGGHTS core it links (most of LIGGGHTS' VTK use)
[ -f "$build/build.ninja" ] || fail "$build/build.ninja not found (the project builds with Ninja: scripts/build.sh)"
core=$(grep -oE -m 1 -- "-I[^ ]*/liggghts-(local|[0-9])[^ /]*/src" "$build/build.ninja" | awk 'NR == 1' | sed 's/^-I//; s|/src$|/build|')
[ -f "$core/build.ninja" ] || fail "the LIGGGHTS core build ($core) not found from $build/build.ninja"
for f in "$build/build.ninja" "$core/build.ninja" "$core/CMakeCache.txt"; do
  if grep -q -e '/usr/include/vtk-9.1' -e 'cmake/vtk-9.1' "$f"; then
    fail "$f uses libvtk9-dev's files (/usr/include/vtk-9.1 or VTK's CMake package): it must use cmake/CfdCpmVTK.cmake"
  fi
done
grep -q '^CFDCPM_VTK_INCLUDE_DIR:INTERNAL=' "$build/CMakeCache.txt" || fail "the build has no CFDCPM_VTK_INCLUDE_DIR"
echo "3. the build uses VTK's runtime libraries and cached headers ($(sed -n 's/^CFDCPM_VTK_INCLUDE_DIR:INTERNAL=//p' "$build/CMakeCache.txt"))"
echo "coexists-with-paraview: OK"
