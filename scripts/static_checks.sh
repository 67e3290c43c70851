#!/usr/bin/env bash
# Static checks (docs/reliability.md): cppcheck over all sources, clang-tidy
# (.clang-tidy: bugprone-*, performance-*) over the library and app sources
# using build-tidy/compile_commands.json. Exits non-zero on any finding.
#   scripts/static_checks.sh            everything
#   scripts/static_checks.sh --no-simbody   clang-tidy only on the CI subset: the TUs
#                                       verified clean that take < 2 min each (wrapping,
#                                       muscles, models, batch records, calibration but
#                                       eval.cpp, the calibration tool, the commands, the
#                                       scene parser); the engine's Simbody TUs cost 1-15 min each
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"
"$ROOT/scripts/install-deps.sh"
cd "$ROOT"
t0=$SECONDS
cppcheck --quiet --std=c++17 --language=c++ --enable=warning,performance,portability \
  --inline-suppr --suppressions-list=.cppcheck-suppressions --error-exitcode=1 -j "$JOBS" \
  -I core/include -I wrapping/include -I muscles/include -I models/include -I engine/include \
  -I forward/include -I batch/include -I report/include -I calibration/include -I calibration/tool \
  -I bench/include -I tools/include -I viewer/include -I apps \
  wrapping/src muscles/src models/src engine/src forward/src batch/src report/src calibration/src \
  calibration/tool bench/src tools/src viewer/src apps
echo "cppcheck: clean ($((SECONDS - t0)) s)"

t0=$SECONDS
cmake -S "$ROOT" -B "$ROOT/build-tidy" -DSINEW_BUILD_BENCHMARKS=OFF -DSINEW_BUILD_TESTS=OFF >/dev/null
files=(wrapping/src/*/*.cpp muscles/src/*.cpp models/src/*.cpp batch/src/records/*.cpp
       calibration/src/{ceres_run,chain,multistart,ngv_fit,osim_edit,osim_output,path_structure,solve}.cpp
       calibration/tool/*.cpp apps/cli_common.cpp apps/cmd_{batch,bench,calibrate,id,model,reactions,report,simulate,version,wrap}.cpp
       bench/src/bench_{calibrate,simulate}.cpp
       apps/main.cpp forward/src/wrap_scene.cpp forward/src/wrap_shapes_numeric.cpp tools/src/setup.cpp)
if [ "${1:-}" != "--no-simbody" ]; then
  files=(wrapping/src/*/*.cpp muscles/src/*.cpp models/src/*.cpp engine/src/*.cpp forward/src/*.cpp
         batch/src/*/*.cpp batch/src/run/mpi/*.cpp report/src/*.cpp calibration/src/*.cpp calibration/tool/*.cpp
         bench/src/*.cpp tools/src/*.cpp viewer/src/*.cpp apps/*.cpp)
fi
# clang-tidy exits non-zero on a finding; the log decides (under pipefail a
# `... | grep && exit 1` would let a failing clang-tidy hide its findings).
printf '%s\n' "${files[@]}" | xargs -P "$JOBS" -n 4 clang-tidy -p "$ROOT/build-tidy" --quiet 2>/dev/null \
  > "$ROOT/build-tidy/clang-tidy.log" || true
if grep -E "(error|warning):" "$ROOT/build-tidy/clang-tidy.log"; then
  echo "clang-tidy: findings (build-tidy/clang-tidy.log)"
  exit 1
fi
echo "clang-tidy: clean on ${#files[@]} files ($((SECONDS - t0)) s)"
