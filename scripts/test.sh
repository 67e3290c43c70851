#!/usr/bin/env bash
# Installs dependencies, builds Sinew with warnings as errors and runs the test
# suite (ctest). `--sanitize` builds and tests under ASan + UBSan in build-asan/
# (clang, -O1 -g1, no benchmarks; any UBSan report or leak fails the test;
# docs/reliability.md). Extra arguments go to ctest (e.g. -R models).
# Works from any directory; reuses the build folder if present.
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"
DIR="$ROOT/build"; EXTRA=("${MAIN_BUILD_FLAGS[@]}")
if [ "${1:-}" = "--sanitize" ]; then
  DIR="$ROOT/build-asan"; # -O1 -g1: line tables for the sanitizer stack traces at a fraction of the -O2 -g
  # compile time (the 2-core CI budget, docs/reliability.md). clang (installed for the
  # fuzzers) compiles the Jet-heavy TUs ~2.3x faster than GCC under -fsanitize
  # (calibration/src/eval.cpp: 84 s vs 194 s); an existing build-asan keeps its compiler.
  export CC="${SINEW_SANITIZE_CC:-clang}" CXX="${SINEW_SANITIZE_CXX:-clang++}"
  EXTRA=(-DCMAKE_BUILD_TYPE=RelWithDebInfo "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O1 -g1"
         -DSINEW_SANITIZE=ON -DSINEW_BUILD_BENCHMARKS=OFF)
  export ASAN_OPTIONS="${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1:strict_string_checks=1}"
  export UBSAN_OPTIONS="${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}"
  export LSAN_OPTIONS="${LSAN_OPTIONS:-suppressions=$ROOT/tests/reliability/lsan.supp:print_suppressions=0}"
  shift
fi
sinew_build "$DIR" -DSINEW_WERROR=ON "${EXTRA[@]}"
cd "$DIR"
ctest --output-on-failure -j "$JOBS" "$@"
