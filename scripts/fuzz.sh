#!/usr/bin/env bash
# libFuzzer targets of fuzz/ (docs/reliability.md): builds them with clang in
# build-fuzz/ (-DSINEW_FUZZ=ON: parser libraries + targets only) and runs them.
#   scripts/fuzz.sh                   build only
#   scripts/fuzz.sh --smoke [SEC]     every target for SEC seconds (default 20; CI)
#   scripts/fuzz.sh TARGET SEC        one target (osim, actuators, storage, wrap_scene,
#                                     manifest, sim_scene, ngv) for SEC seconds
# The generated corpus is kept in build-fuzz/corpus/<target>/ (seeds: fuzz/corpus/
# <target>/ plus files from data/), crashes in build-fuzz/artifacts/. Prints one
# line per run: executions, cov: and ft: (libFuzzer's edge / feature coverage).
# FUZZ_TIMEOUT (default 5 s wall per input: the machine is shared) is the hang limit.
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"
DIR="$ROOT/build-fuzz"
TARGETS=(osim actuators storage wrap_scene manifest sim_scene ngv)
if [ -z "${FUZZ_NO_BUILD:-}" ]; then  # FUZZ_NO_BUILD=1: run the binaries as built
  "$ROOT/scripts/install-deps.sh"
  CC=clang CXX=clang++ cmake -S "$ROOT" -B "$DIR" -DSINEW_FUZZ=ON -DCMAKE_BUILD_TYPE=RelWithDebInfo >/dev/null
  cmake --build "$DIR" -j "$JOBS" >/dev/null
fi

seeds() {  # extra seed files from data/ (comma-separated for -seed_inputs)
  local d="$ROOT/data"
  case "$1" in
    osim) echo "$d/arm26/arm26.osim,$d/arm26/versions/core_ID_tests_v10901.osim" ;;
    actuators) echo "$d/arm26/arm26_Reserve_Actuators_tutorial.xml" ;;
    storage) echo "$d/arm26/arm26_InitialStates.sto,$d/arm26/muscle_emg.sto,$d/arm26/arm26_InverseKinematics_tutorial.mot" ;;
    manifest) echo "$d/arm26/batch/manifest.csv" ;;
    sim_scene) echo "$d/scenes/ribcage.json" ;;
    *) echo "" ;;
  esac
}

run_target() {  # run_target <name> <seconds>
  local name="$1" secs="$2" work="$DIR/corpus/$1" log="$DIR/fuzz_$1.log" s
  mkdir -p "$work" "$DIR/artifacts"
  s="$(seeds "$name")"
  # FUZZ_SEED (default 1): a fixed mutation sequence, so a CI smoke replays the runs
  # checked before landing; FUZZ_SEED=0 lets libFuzzer pick one (long local runs).
  local args=(-seed="${FUZZ_SEED:-1}" -max_total_time="$secs" -timeout="${FUZZ_TIMEOUT:-5}" -rss_limit_mb=2048 -print_final_stats=1
              -artifact_prefix="$DIR/artifacts/$name-" "$work" "$ROOT/fuzz/corpus/$name")
  [ -n "$s" ] && args+=(-seed_inputs="$s")
  if ! "$DIR/fuzz/fuzz_$name" "${args[@]}" >"$log" 2>&1; then
    echo "fuzz_$name: FAILED (log $log)"; grep -E "FUZZ FINDING|ERROR:|SUMMARY:|Test unit written" "$log" | head -20
    return 1
  fi
  local execs cov ft
  execs="$(grep -o 'stat::number_of_executed_units: [0-9]*' "$log" | grep -o '[0-9]*$')"
  cov="$(grep -oE 'cov: [0-9]+' "$log" | tail -1)"
  ft="$(grep -oE 'ft: [0-9]+' "$log" | tail -1)"
  echo "fuzz_$name: ${secs}s, $execs executions, $cov, $ft, corpus $(ls "$work" | wc -l) files, no findings"
}

if [ "${1:-}" = "--smoke" ]; then
  rc=0
  for t in "${TARGETS[@]}"; do run_target "$t" "${2:-20}" || rc=1; done
  exit $rc
elif [ $# -ge 1 ]; then
  run_target "$1" "${2:-60}"
fi
