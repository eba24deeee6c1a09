#!/usr/bin/env bash
# Builds and runs every benchmark in bench/ (Release, Google Benchmark). Extra arguments go to
# the benchmark binary, e.g. tools/bench.sh --benchmark_filter=Rom
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
build=${EXOSTUDIO_BENCH_BUILD:-$here/build-bench}
gen=(); command -v ninja >/dev/null && gen=(-G Ninja)
cmake -S "$here" -B "$build" "${gen[@]}" -DCMAKE_BUILD_TYPE=Release -DEXOSTUDIO_BUILD_BENCH=ON \
  -DEXOSTUDIO_BUILD_GUI=OFF -DEXOSTUDIO_BUILD_TESTS=OFF -DEXOSTUDIO_BUILD_APPS=OFF >/dev/null
cmake --build "$build" --target exo_bench
"$build/bench/exo_bench" "$@"
