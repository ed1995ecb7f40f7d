#!/usr/bin/env bash
# Builds flexbeam and the whole test suite with AddressSanitizer and
# UndefinedBehaviorSanitizer (-DFLEXBEAM_SANITIZE=ON) in build-asan and runs
# every test with ctest. Any sanitizer report fails its test: ASan aborts on
# its first error, and UB is fatal (-fno-sanitize-recover=undefined).
# Usage: ./tests/sanitize.sh [extra ctest arguments]
# Environment: JOBS (default: nproc), BUILD_DIR (default: <root>/build-asan),
# CXX (the compiler; default: the system's c++, gcc on Debian).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${BUILD_DIR:-$root/build-asan}"
jobs="${JOBS:-$(nproc 2>/dev/null || echo 2)}"
launcher=()
if command -v ccache > /dev/null; then
    launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
fi
# The validation programs are not tests (ctest runs none of them): left out.
# -O1: instrumented -O3 code takes about twice as long to compile, and the
# sanitizers' checks are the same.
cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
      -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g" -DFLEXBEAM_SANITIZE=ON \
      -DFLEXBEAM_BUILD_VALIDATION=OFF "${launcher[@]}"
# halt_on_error: the first report ends the program (and fails the test);
# detect_leaks: LeakSanitizer at exit. The same options hold for the test
# discovery that runs at build time.
export ASAN_OPTIONS="${ASAN_OPTIONS:-halt_on_error=1:detect_leaks=1:strict_string_checks=1:check_initialization_order=1}"
export UBSAN_OPTIONS="${UBSAN_OPTIONS:-halt_on_error=1:print_stacktrace=1}"
cmake --build "$build" -j "$jobs"
ctest --test-dir "$build" --output-on-failure -j "$jobs" "$@"
