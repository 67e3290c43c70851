#!/usr/bin/env python3
"""Checks OUT/report.html of a small `sinew calibrate` run (see CMakeLists.txt).

Usage: check_report.py SINEW CHECK_PAGE RUN_DIR WORK_DIR

1. moment_arms.csv against calibration.json (computed here, independently of
   the C++ page): Eq. (17) mean |error| per moment arm of the obstacle-set model
   and of the engine, and J = sum (target - model)^2 over the calibration rows
   (which only matches when the CSV's calibration targets carry the run's noise).
2. The page in headless Chromium, offline, no console errors, and its own
   counts (sinew-check) against the run's design and the CSV.
3. `sinew report RUN_DIR` rewrites report.html byte for byte.
4. Without moment_arms.csv and cost_history.csv the page still renders (cost
   histories from calibration.json, no moment-arm charts, red box from Eq. 17).
5. A malformed cost_history.csv row is an error naming file, line and column.
"""
import csv
import json
import os
import re
import shutil
import subprocess
import sys

FLAG_MM = 1.0  # report/include/sinew/report/calibration_report.hpp kReportFlagMm


def fail(msg):
    sys.exit("check_report: FAIL: " + msg)


def close(a, b, rel, abs_tol=1e-9):
    return abs(a - b) <= max(abs_tol, rel * max(abs(a), abs(b)))


def num(s):
    return float(s) if s != "" else float("nan")


def check_page(check, page, expect):
    cmd = [sys.executable, check, page] + ["--expect=%s=%s" % (k, v) for k, v in sorted(expect.items())]
    r = subprocess.run(cmd, capture_output=True, text=True)
    sys.stdout.write(r.stdout)
    if r.returncode != 0:
        fail("check_page on %s:\n%s" % (page, r.stderr))


def main():
    sinew, check, run, work = sys.argv[1:5]
    with open(os.path.join(run, "calibration.json")) as f:
        cal = json.load(f)
    with open(os.path.join(run, "moment_arms.csv")) as f:
        rows = list(csv.DictReader(f))
    muscles = [m["muscle"] for m in cal["muscles"]]
    if muscles != ["BICshort", "TRIlat"]:
        fail("unexpected muscles %s" % muscles)

    # 1. CSV vs JSON.
    arms = [(m["muscle"], c) for m in cal["muscles"] for c in m["coordinates"]]
    flagged = flagged_mean = 0
    points = 0
    for mus, coord in arms:
        val = [r for r in rows if r["muscle"] == mus and r["coordinate"] == coord and r["set"] == "validation"]
        calr = [r for r in rows if r["muscle"] == mus and r["coordinate"] == coord and r["set"] == "calibration"]
        if len(val) != 6 or len(calr) != 8:
            fail("%s/%s: %d validation / %d calibration rows, expected 6 / 8" % (mus, coord, len(val), len(calr)))
        em = [abs(num(r["model_mm"]) - num(r["target_mm"])) for r in val]
        ee = [abs(num(r["engine_mm"]) - num(r["target_mm"])) for r in val if r["engine_mm"] != ""]
        m = next(x for x in cal["muscles"] if x["muscle"] == mus)
        want = m["validation_mean_abs_mm"][coord]
        if not close(sum(em) / len(em), want, 1e-6):
            fail("%s/%s: mean |model - target| from the CSV %.9g mm, calibration.json %.9g" % (mus, coord,
                                                                                               sum(em) / len(em), want))
        want_e = cal["engine_validation_mean_abs_mm"][mus + "/" + coord]
        if len(ee) != 6 or not close(sum(ee) / len(ee), want_e, 1e-6):
            fail("%s/%s: engine mean |error| from the CSV %s, calibration.json %.9g" % (mus, coord, ee, want_e))
        if max(max(em), max(ee)) > FLAG_MM:
            flagged += 1
        if max(want, want_e) > FLAG_MM:
            flagged_mean += 1
        points += 3 * len(val)  # target, model, engine markers
    for m in cal["muscles"]:
        j = sum((num(r["target_mm"]) - num(r["model_smooth_mm"])) ** 2 for r in rows
                if r["muscle"] == m["muscle"] and r["set"] == "calibration")
        if not close(j, m["cost_mm2"], 1e-6, 1e-9):
            fail("%s: J from the CSV's calibration rows %.6g mm^2, calibration.json %.6g (noise not reproduced?)"
                 % (m["muscle"], j, m["cost_mm2"]))
    if flagged < 1:  # noisy targets (+-20 % + +-2 mm): some held-out error exceeds 1 mm
        fail("no moment arm over %g mm: the red box is not exercised" % FLAG_MM)
    print("check_report: CSV matches calibration.json (%d moment arms, %d over %g mm)" % (len(arms), flagged, FLAG_MM))

    # 2. The page. Design: 2 muscles; BICshort crosses 2 coordinates, TRIlat 1;
    # per muscle 2 cost charts (per iteration, per evaluation) with 2 starts x 4
    # variants (LM / dogleg x analytic / numeric) and one of the best run; a
    # moment-arm chart per moment arm (target, model, engine); 2 validation bar
    # charts (mean, max) with 2 groups (model, engine).
    design = {"muscles": 2, "charts": 2 * 3 + 3 + 2, "cost_iteration_charts": 2, "cost_iteration_series": 8,
              "cost_fevals_charts": 2, "cost_fevals_series": 8, "cost_best_charts": 2, "cost_best_series": 1,
              "momentarm_charts": 3, "momentarm_series": 3,
              "validation_mean_charts": 1, "validation_mean_series": 2, "validation_max_charts": 1,
              "validation_max_series": 2, "table1_rows": 2, "muscle_rows": 2, "comparison_rows": 8,
              "series": 2 * (2 * 8 + 1) + 3 * 3 + 2 * 2, "flagged": flagged, "moment_arm_points": points}
    page = os.path.join(run, "report.html")
    check_page(check, page, design)
    with open(page, encoding="utf-8") as f:
        text = f.read()
    bad = re.findall(r"[^A-Za-z_](nan|inf|-nan)[^A-Za-z_]", text, re.IGNORECASE)
    if bad:
        fail("report.html contains non-finite numbers: %s" % bad[:5])

    # 3. Regeneration is byte-identical.
    with open(page, "rb") as f:
        before = f.read()
    r = subprocess.run([sinew, "report", run], capture_output=True, text=True)
    if r.returncode != 0 or "report.html" not in r.stdout:
        fail("sinew report %s: exit %d: %s %s" % (run, r.returncode, r.stdout, r.stderr))
    with open(page, "rb") as f:
        after = f.read()
    if after != before:
        fail("sinew report rewrote report.html differently (%d vs %d bytes)" % (len(after), len(before)))
    print("check_report: sinew report regenerates report.html byte for byte (%d bytes)" % len(after))

    # 4. Fallbacks without the CSVs.
    shutil.rmtree(work, ignore_errors=True)
    bare = os.path.join(work, "bare")
    os.makedirs(bare)
    shutil.copy(os.path.join(run, "calibration.json"), bare)
    r = subprocess.run([sinew, "report", bare], capture_output=True, text=True)
    if r.returncode != 0:
        fail("sinew report %s: %s" % (bare, r.stderr))
    check_page(check, os.path.join(bare, "report.html"),
               {"muscles": 2, "momentarm_charts": 0, "validation_max_charts": 0, "validation_mean_charts": 1,
                "cost_iteration_charts": 2, "cost_iteration_series": 1, "cost_best_charts": 0, "comparison_rows": 8,
                "flagged": flagged_mean})

    # 5. A malformed row.
    bad = os.path.join(work, "bad")
    os.makedirs(bad)
    shutil.copy(os.path.join(run, "calibration.json"), bad)
    with open(os.path.join(run, "cost_history.csv")) as f:
        lines = f.read().splitlines()
    c = lines[2].split(",")
    c[6] = "abc"
    lines[2] = ",".join(c)
    with open(os.path.join(bad, "cost_history.csv"), "w") as f:
        f.write("\n".join(lines) + "\n")
    r = subprocess.run([sinew, "report", bad], capture_output=True, text=True)
    want = "cost_history.csv:3: column 'cost_mm2': expected a number, got 'abc'"
    if r.returncode == 0 or want not in r.stderr:
        fail("malformed cost_history.csv: exit %d, stderr %r (expected %r)" % (r.returncode, r.stderr, want))
    if os.path.exists(os.path.join(bad, "report.html")):
        fail("a report.html was written despite the error")
    print("check_report: OK")


if __name__ == "__main__":
    main()
