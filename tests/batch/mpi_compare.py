#!/usr/bin/env python3
"""`mpirun -np 2 sinew batch` gives the same results as the single-process run.

Usage: mpi_compare.py MPIEXEC SINEW DATA_DIR WORK_DIR

Runs 6 shipped arm26 trials (0.3 s each) once with `sinew batch --jobs 2` and
once under `MPIEXEC --oversubscribe --allow-run-as-root -np 2`, then checks:
every file of every trial directory is byte-identical, summary.csv is identical
except the wall-time column, both report.html files exist and the MPI summary
lists every trial exactly once, all ok.
"""
import csv
import filecmp
import os
import shutil
import subprocess
import sys

mpiexec, sinew, data, work = sys.argv[1:5]
shutil.rmtree(work, ignore_errors=True)
os.makedirs(work)
args = ["batch", "--model", os.path.join(data, "arm26", "arm26.osim"),
        "--motions", os.path.join(data, "arm26", "batch", "sh*_el020_125_f1*.mot"),
        "--reserves", os.path.join(data, "arm26", "arm26_Reserve_Actuators.xml"),
        "--start", "0", "--end", "0.3", "--quiet"]
single, mpi = os.path.join(work, "single"), os.path.join(work, "mpi")


def fail(msg):
    sys.exit("mpi_compare: FAIL: " + msg)


r = subprocess.run([sinew] + args + ["--out", single, "--jobs", "2"], capture_output=True, text=True)
if r.returncode != 0:
    fail("single-process run: %s %s" % (r.stdout, r.stderr))
r = subprocess.run([mpiexec, "--oversubscribe", "--allow-run-as-root", "-np", "2", sinew] + args + ["--out", mpi],
                   capture_output=True, text=True, timeout=300)
print(r.stdout.strip())
if r.returncode != 0:
    fail("mpirun: exit %d\n%s\n%s" % (r.returncode, r.stdout, r.stderr))
if "2 MPI rank(s)" not in r.stdout:
    fail("the run did not report 2 MPI ranks: " + r.stdout)

trials = sorted(d for d in os.listdir(single) if os.path.isdir(os.path.join(single, d)))
if len(trials) != 6:
    fail("expected 6 trial directories, got %s" % trials)
for t in trials:
    names = sorted(os.listdir(os.path.join(single, t)))
    if names != sorted(os.listdir(os.path.join(mpi, t))):
        fail("file lists differ for trial " + t)
    _, mismatch, errors = filecmp.cmpfiles(os.path.join(single, t), os.path.join(mpi, t), names, shallow=False)
    if mismatch or errors:
        fail("trial %s: files differ: %s %s" % (t, mismatch, errors))


def rows(path):
    with open(path) as f:
        rd = csv.DictReader(f)
        return [{k: v for k, v in row.items() if k != "wall_s"} for row in rd]


a, b = rows(os.path.join(single, "summary.csv")), rows(os.path.join(mpi, "summary.csv"))
if a != b:
    fail("summary.csv differs (ignoring wall_s)")
if sorted({row["trial"] for row in b}) != trials or any(row["status"] != "ok" for row in b):
    fail("MPI summary does not list every trial once as ok")
for d in (single, mpi):
    if not os.path.isfile(os.path.join(d, "report.html")):
        fail("no report.html in " + d)
print("mpi_compare: OK: %d trials, %d files each identical" % (len(trials), len(names)))
