#!/usr/bin/env bash
# Builds (if needed) and runs the cpm-core micro-benchmark: ns per particle for
# one full CPM step on the Table 3 case (24,750 particles, 3 x 15 x 45 cells,
# packed bed). Prints a table: phase, ns/particle-step (median of repeats).
#
# usage: bench/run-core-bench.sh [cpm_core_bench options, e.g. --repeats 9 --stress hc]
# env:   BUILD_DIR (default <repo>/build-bench), a Release build of cpm-core only.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${BUILD_DIR:-$root/build-bench}"
if [[ ! -f "$build/CMakeCache.txt" ]]; then
  generator=()
  command -v ninja >/dev/null && generator=(-G Ninja)
  cmake -S "$root" -B "$build" "${generator[@]}" -DCMAKE_BUILD_TYPE=Release \
    -DCFDCPM_WITH_LIGGGHTS=OFF -DCFDCPM_WITH_OPENFOAM=OFF -DCFDCPM_BUILD_TESTS=OFF -DCFDCPM_BUILD_BENCH=ON >/dev/null
fi
cmake --build "$build" --target cpm_core_bench >/dev/null
exec "$build/bench/cpm_core_bench" "$@"
