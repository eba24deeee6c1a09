#!/usr/bin/env bash
# Builds the libFuzzer target of the device-file reader with clang 14 (ASan + UBSan + fuzzer
# coverage on every library) and runs it for a bounded time on the seed corpus.
#   tools/fuzz-config.sh [SECONDS] [BUILD_DIR]      (defaults: 60, build-fuzz/ in this tree)
# Exit 0 when no crash was found; libFuzzer's exit code (crash, leak, timeout) otherwise, with the
# reproducer left in the build directory. Prints the executions and the crash count at the end.
set -euo pipefail
seconds="${1:-60}"
root="$(cd "$(dirname "$0")/.." && pwd)"
# The default build directory lives in this tree: a directory outside it (say /tmp) outlives the
# clone and holds a CMake cache of another source tree, which CMake refuses.
build="${2:-${root}/build-fuzz}"
flags="-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer -g -O1"
mkdir -p "${build}"
cmake -S "${root}" -B "${build}" -G Ninja \
  -DCMAKE_CXX_COMPILER=clang++-14 -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_CXX_FLAGS="${flags}" -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=address,undefined" \
  -DEXOSTUDIO_FUZZ=ON -DEXOSTUDIO_BUILD_GUI=OFF -DEXOSTUDIO_BUILD_APPS=OFF -DEXOSTUDIO_BUILD_TESTS=ON \
  -DEXOSTUDIO_WERROR=OFF > "${build}/configure.log"
cmake --build "${build}" --target fuzz_config_reader -j2 > "${build}/build.log"
work="${build}/fuzz-corpus"   # grows across runs; the committed seeds stay untouched
mkdir -p "${work}" "${build}/fuzz-artifacts"
log="${build}/fuzz.log"
set +e
UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 ASAN_OPTIONS=detect_leaks=1 \
  "${build}/tests/fuzz/fuzz_config_reader" -max_total_time="${seconds}" -timeout=10 -rss_limit_mb=2048 \
  -max_len=65536 -print_final_stats=1 -artifact_prefix="${build}/fuzz-artifacts/" \
  "${work}" "${root}/tests/fuzz/corpus" > "${log}" 2>&1
rc=$?
set -e
execs=$(grep -o 'stat::number_of_executed_units: *[0-9]*' "${log}" | grep -o '[0-9]*$' || echo "?")
crashes=$(ls "${build}/fuzz-artifacts" | grep -c -E '^(crash|leak|timeout|oom)-' || true)
echo "fuzz_config_reader: ${seconds} s, executions ${execs}, crashes ${crashes}, exit ${rc} (log ${log})"
[ "${rc}" -eq 0 ] && [ "${crashes}" -eq 0 ]
