#!/usr/bin/env bash
# Builds and runs every benchmark in bench/ (Release, Google Benchmark). Extra arguments go to
# the benchmark binary, e.g. tools/bench.sh --benchmark_filter=Rom
#
#   tools/bench.sh --compare [--repetitions N]
# builds exo_bench and exostudio-cli and runs bench/numpy_baseline.py: the four 1801-sample
# curves in C++ and in NumPy (Debian's python3-numpy), checked against each other to 1e-9 and
# timed in the same run; prints C++ us, NumPy us, ratio, target, pass/fail (exit 1 on a fail).
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
build=${EXOSTUDIO_BENCH_BUILD:-$here/build-bench}
gen=(); command -v ninja >/dev/null && gen=(-G Ninja)
if [ "${1:-}" = "--compare" ]; then
  shift
  # The CLI draws plots, so it needs the widgets: this build has the GUI and the apps, no tests.
  cmake -S "$here" -B "$build" "${gen[@]}" -DCMAKE_BUILD_TYPE=Release -DEXOSTUDIO_BUILD_BENCH=ON \
    -DEXOSTUDIO_BUILD_GUI=ON -DEXOSTUDIO_BUILD_TESTS=OFF -DEXOSTUDIO_BUILD_APPS=ON >/dev/null
  cmake --build "$build" --target exo_bench exostudio-cli
  exec /usr/bin/python3 "$here/bench/numpy_baseline.py" --bench "$build/bench/exo_bench" \
    --cli "$build/app/cli/exostudio-cli" "$@"
fi
cmake -S "$here" -B "$build" "${gen[@]}" -DCMAKE_BUILD_TYPE=Release -DEXOSTUDIO_BUILD_BENCH=ON \
  -DEXOSTUDIO_BUILD_GUI=OFF -DEXOSTUDIO_BUILD_TESTS=OFF -DEXOSTUDIO_BUILD_APPS=OFF >/dev/null
cmake --build "$build" --target exo_bench
"$build/bench/exo_bench" "$@"
