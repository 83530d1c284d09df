#!/usr/bin/env bash
# The README's test command: install what is missing, build, run all tests.
# Arguments go to ctest, e.g.  scripts/run-tests.sh -L unit   (fast tests only)
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=${CFDCPM_BUILD_DIR:-$root/build}
bash "$root/scripts/setup-deps.sh"
bash "$root/scripts/build.sh"
ctest --test-dir "$build" --output-on-failure -j 2 "$@"
