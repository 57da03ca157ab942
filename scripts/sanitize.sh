#!/usr/bin/env bash
# The whole test suite under AddressSanitizer + UndefinedBehaviorSanitizer (clang), in
# build-fuzz/ (the same build the fuzz targets use: scripts/fuzz.sh).
#
#   scripts/sanitize.sh [CTEST ARGS ...]      e.g. scripts/sanitize.sh -R Features
#
# Any sanitizer report fails the test it happens in (halt_on_error). Leak reports of the
# uninstrumented libraries' one-time allocations are suppressed (fuzz/lsan.supp).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${LGT_FUZZ_DIR:-$root/build-fuzz}"
cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ -DLGT_FUZZ=ON \
  -DLGT_BUILD_TESTS=ON -DLGT_BUILD_BENCHMARKS=OFF >/dev/null
cmake --build "$build" -j "${LGT_JOBS:-2}"
export SUMO_HOME="${SUMO_HOME:-/usr/share/sumo}"
export ASAN_OPTIONS="${ASAN_OPTIONS:-detect_leaks=1:halt_on_error=1:abort_on_error=0}"
export LSAN_OPTIONS="${LSAN_OPTIONS:-suppressions=$root/fuzz/lsan.supp:print_suppressions=0}"
export UBSAN_OPTIONS="${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}"
cd "$build"
# Instrumented code runs 2-5x slower: a longer per-test timeout than scripts/test.sh's.
ctest --output-on-failure -j "${LGT_TEST_JOBS:-2}" --timeout 2700 "$@"
