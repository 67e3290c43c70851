#!/usr/bin/env bash
# Installs dependencies, builds Sinew (Release) and runs the main job on the
# bundled arm26 data. Works from any directory; reuses build/ if present (the
# same build as scripts/test.sh).
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"
sinew_build "$ROOT/build" "${MAIN_BUILD_FLAGS[@]}"
cd "$ROOT"
./build/apps/sinew id --out "$ROOT/results/arm26" "$@"
