#!/usr/bin/env bash
# Configure (first time) and build CFD-CPM into ${CFDCPM_BUILD_DIR:-build}.
# Extra CMake options for the first configure: CFDCPM_CMAKE_ARGS, e.g.
#   CFDCPM_CMAKE_ARGS="-DCFDCPM_LIGGGHTS_SOURCE=$HOME/LIGGGHTS-PUBLIC" scripts/build.sh
# Heavy third-party builds are cached in ${CFDCPM_CACHE:-~/.cache/cfd-cpm}.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=${CFDCPM_BUILD_DIR:-$root/build}
if [ ! -f "$build/CMakeCache.txt" ]; then
  # shellcheck disable=SC2086
  cmake -S "$root" -B "$build" -G Ninja ${CFDCPM_CMAKE_ARGS:-}
fi
cmake --build "$build"
