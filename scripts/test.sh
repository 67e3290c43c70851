#!/usr/bin/env bash
# Installs dependencies, builds Sinew with warnings as errors and runs the test
# suite (ctest). `--sanitize` builds and tests under ASan + UBSan in build-asan/.
# Works from any directory; reuses the build folder if present.
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"
DIR="$ROOT/build"; EXTRA=(-DCMAKE_BUILD_TYPE=Release)
if [ "${1:-}" = "--sanitize" ]; then
  DIR="$ROOT/build-asan"; EXTRA=(-DCMAKE_BUILD_TYPE=RelWithDebInfo -DSINEW_SANITIZE=ON -DSINEW_BUILD_BENCHMARKS=OFF)
  shift
fi
sinew_build "$DIR" -DSINEW_WERROR=ON "${EXTRA[@]}"
cd "$DIR"
ctest --output-on-failure -j "$JOBS" "$@"
