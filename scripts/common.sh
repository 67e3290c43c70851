# Shared by demo.sh and test.sh: locate the project, install deps, configure and build.
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
JOBS="${SINEW_JOBS:-$(nproc 2>/dev/null || echo 2)}"
# The one configuration of build/: demo.sh and test.sh build the same tree, so
# a new user's second command does not rebuild it.
MAIN_BUILD_FLAGS=(-DCMAKE_BUILD_TYPE=Release -DSINEW_WERROR=ON)
sinew_build() {  # sinew_build <build-dir> <cmake args...>
  local dir="$1"; shift
  "$ROOT/scripts/install-deps.sh"
  cmake -S "$ROOT" -B "$dir" "$@" >/dev/null
  cmake --build "$dir" -j "$JOBS"
}
