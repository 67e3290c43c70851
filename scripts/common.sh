# Shared by demo.sh and test.sh: locate the project, install deps, configure and build.
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
JOBS="${SINEW_JOBS:-$(nproc 2>/dev/null || echo 2)}"
sinew_build() {  # sinew_build <build-dir> <cmake args...>
  local dir="$1"; shift
  "$ROOT/scripts/install-deps.sh"
  cmake -S "$ROOT" -B "$dir" "$@" >/dev/null
  cmake --build "$dir" -j "$JOBS"
}
