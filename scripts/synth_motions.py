#!/usr/bin/env python3
"""Synthesize smooth arm26 motions for `sinew batch` (standard library only).

Each motion is 1 s at 120 Hz (121 rows) of the two arm26 coordinates, in
degrees (.mot, inDegrees=yes):

  elbow(t)    = e_lo + (e_hi - e_lo) * (1 - cos(2*pi*f_e*t)) / 2
  shoulder(t) = s_0 + a_s * (1 - cos(2*pi*f_s*t)) / 2

The raised-cosine profiles are C-infinity smooth and start at rest
(zero velocity at t = 0). The grid varies elbow speed (f_e), elbow range
(e_lo..e_hi) and shoulder elevation (s_0); all values stay inside the arm26
joint ranges (elbow 0..130 deg, shoulder -90..180 deg) -- checked below.
Note: shoulder elevation stays <= 30 deg: above ~35 deg the NGV solver
reports the BIClong origin inside the humeral-head ellipsoid BIClonghh
(sinew batch then records the trial as failed).

Usage: scripts/synth_motions.py [OUT_DIR]   (default data/arm26/batch)
Writes OUT_DIR/<trial>.mot and OUT_DIR/manifest.csv (paths relative to it).
"""
import math
import os
import sys

RATE_HZ = 120
DURATION_S = 1.0
ELBOW_SPEEDS_HZ = [0.5, 0.75, 1.0, 1.25]          # flexion cycles per second
ELBOW_RANGES_DEG = [(10.0, 90.0), (20.0, 125.0)]  # (low, high)
SHOULDER_BASE_DEG = [-40.0, -10.0, 15.0]          # elevation offset (see note)
SHOULDER_AMP_DEG = 15.0
SHOULDER_FREQ_HZ = 0.5
ELBOW_LIMITS = (0.0, 130.0)
SHOULDER_LIMITS = (-90.0, 180.0)


def profile(lo, hi, freq, t):
    return lo + (hi - lo) * (1.0 - math.cos(2.0 * math.pi * freq * t)) / 2.0


def write_mot(path, name, rows):
    with open(path + ".tmp", "w", newline="\n") as f:
        f.write(name + "\n")
        f.write("version=1\n")
        f.write("nRows=%d\n" % len(rows))
        f.write("nColumns=3\n")
        f.write("inDegrees=yes\n")
        f.write("endheader\n")
        f.write("time\tr_shoulder_elev\tr_elbow_flex\n")
        for t, s, e in rows:
            f.write("%.8f\t%.8f\t%.8f\n" % (t, s, e))
    os.replace(path + ".tmp", path)


def main():
    out = sys.argv[1] if len(sys.argv) > 1 else os.path.join("data", "arm26", "batch")
    os.makedirs(out, exist_ok=True)
    n = int(round(DURATION_S * RATE_HZ)) + 1
    manifest = ["trial,model,motion,reserves,start,end,lowpass,criterion,exponent"]
    for s0 in SHOULDER_BASE_DEG:
        for (lo, hi) in ELBOW_RANGES_DEG:
            for fe in ELBOW_SPEEDS_HZ:
                sign = "m" if s0 < 0 else "p"
                trial = "sh%s%02d_el%03d_%03d_f%03d" % (sign, abs(s0), lo, hi, round(fe * 100))
                rows = []
                for i in range(n):
                    t = i / RATE_HZ
                    e = profile(lo, hi, fe, t)
                    s = profile(s0, s0 + SHOULDER_AMP_DEG, SHOULDER_FREQ_HZ, t)
                    assert ELBOW_LIMITS[0] <= e <= ELBOW_LIMITS[1], (trial, e)
                    assert SHOULDER_LIMITS[0] <= s <= SHOULDER_LIMITS[1], (trial, s)
                    rows.append((t, s, e))
                write_mot(os.path.join(out, trial + ".mot"), trial, rows)
                manifest.append("%s,../arm26.osim,%s.mot,../arm26_Reserve_Actuators.xml,,,6,physiological,2"
                                % (trial, trial))
    with open(os.path.join(out, "manifest.csv.tmp"), "w", newline="\n") as f:
        f.write("\n".join(manifest) + "\n")
    os.replace(os.path.join(out, "manifest.csv.tmp"), os.path.join(out, "manifest.csv"))
    print("wrote %d motions and manifest.csv to %s" % (len(manifest) - 1, out))


if __name__ == "__main__":
    main()
