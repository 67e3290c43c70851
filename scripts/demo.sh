#!/usr/bin/env bash
# Installs dependencies, builds Sinew (Release) and runs the main job on the
# bundled arm26 data. Works from any directory; reuses build/ if present.
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"
sinew_build "$ROOT/build" -DCMAKE_BUILD_TYPE=Release
cd "$ROOT"
if ./build/apps/sinew --help | grep -q "^  id "; then
  ./build/apps/sinew id --out "$ROOT/results/arm26" "$@"
else
  ./build/apps/sinew model "$ROOT/data/arm26/arm26.osim" "$@"
fi
