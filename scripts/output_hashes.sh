#!/usr/bin/env bash
# Runs the main commands on the bundled data and prints one SHA-256 per output
# file, with run-dependent fields (wall/CPU times, real-time factors, absolute
# output paths) removed first, so that two builds can be compared byte for byte:
#   scripts/output_hashes.sh BUILD_DIR WORK_DIR > hashes.txt
# Covers `sinew id` (the demo), `sinew batch` of the 24 shipped trials,
# `sinew calibrate` (seed 1, all arm26 muscles), `sinew simulate` of the ribcage
# scene and `sinew wrap` of every scene in data/scenes/.
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
EXE="$(cd "$1" && pwd)/apps/sinew"
W="$2"
rm -rf "$W"; mkdir -p "$W"
cd "$ROOT"
D=data/arm26
"$EXE" id --out "$W/id" > "$W/id.log" 2>&1
"$EXE" batch --manifest $D/batch/manifest.csv --out "$W/batch" --jobs 2 --quiet > "$W/batch.log" 2>&1 || true
T="$W/targets"
"$EXE" calibrate --model $D/arm26.osim --make-targets 24,25 --seed 1 --out "$T" > "$W/targets.log" 2>&1
"$EXE" calibrate --model $D/arm26.osim --muscle all --motion "$T/calibration_q.mot" \
  --moment-arms "$T/calibration_MuscleAnalysis_MomentArm_r_shoulder_elev.sto" "$T/calibration_MuscleAnalysis_MomentArm_r_elbow_flex.sto" \
  --validate "$T/validation_q.mot" "$T/validation_MuscleAnalysis_MomentArm_r_shoulder_elev.sto" \
             "$T/validation_MuscleAnalysis_MomentArm_r_elbow_flex.sto" \
  --seed 1 --jobs 2 --out "$W/calibrate" > "$W/calibrate.log" 2>&1
"$EXE" simulate data/scenes/ribcage.json --out "$W/ribcage" > "$W/ribcage.log" 2>&1
for s in data/scenes/*.json fuzz/corpus/wrap_scene/*.json; do
  "$EXE" wrap "$s" --json > "$W/wrap_$(basename "$s" .json).json" 2>&1 || true
done
python3 "$ROOT/scripts/normalize_outputs.py" "$W"
# Pages: `sinew report` re-renders OUT/report.html from the files in OUT alone.
# With a reference folder REF (this script's WORK_DIR of another build), this
# build re-renders REF's batch and calibration pages; they must equal REF's bytes.
if [ -n "${3:-}" ]; then
  for d in batch calibrate; do
    rm -rf "$W/rerender/$d"; mkdir -p "$W/rerender"; cp -r "$3/$d" "$W/rerender/$d"
    rm "$W/rerender/$d/report.html"
    "$EXE" report "$W/rerender/$d" > /dev/null
    if cmp -s "$3/$d/report.html" "$W/rerender/$d/report.html"; then echo "same    $d/report.html re-rendered from $3/$d";
    else echo "DIFFERS $d/report.html re-rendered from $3/$d"; fi
  done
fi
