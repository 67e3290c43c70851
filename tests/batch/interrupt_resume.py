#!/usr/bin/env python3
"""SIGINT/SIGTERM during `sinew batch`, then resume.

Usage: interrupt_resume.py SINEW DATA_DIR WORK_DIR [--signal INT|TERM] [--jobs N]

Starts `sinew batch` on 12 shipped arm26 motions as a child process, sends the
signal as soon as the first trial directory is complete, and checks: exit
status 128+signal, the "interrupted by" message, at least one and fewer than 12
complete trial directories, no temporary (partial) trial directory. Then reruns
the same command and checks that exactly the kept trials are reported as
skipped and that all 12 are complete.
"""
import argparse
import os
import re
import shutil
import signal
import subprocess
import sys
import time

ap = argparse.ArgumentParser()
ap.add_argument("sinew")
ap.add_argument("data")
ap.add_argument("work")
ap.add_argument("--signal", default="INT", choices=["INT", "TERM"])
ap.add_argument("--jobs", default="1")
a = ap.parse_args()
sig = signal.SIGINT if a.signal == "INT" else signal.SIGTERM
out = os.path.join(a.work, "out")
shutil.rmtree(a.work, ignore_errors=True)
os.makedirs(a.work)
cmd = [a.sinew, "batch", "--model", os.path.join(a.data, "arm26", "arm26.osim"),
       "--motions", os.path.join(a.data, "arm26", "batch", "sh*_el0*_f1*.mot"),
       "--reserves", os.path.join(a.data, "arm26", "arm26_Reserve_Actuators.xml"),
       "--out", out, "--jobs", a.jobs, "--no-report"]
TOTAL = 12  # 3 shoulder offsets x 2 elbow ranges x 2 frequencies (f100, f125)


def fail(msg):
    sys.exit("interrupt_resume: FAIL: " + msg)


def complete_trials():
    if not os.path.isdir(out):
        return []
    return sorted(d for d in os.listdir(out)
                  if not d.startswith(".") and os.path.isfile(os.path.join(out, d, "input_hash.txt")))


p = subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
t0 = time.time()
while not complete_trials():
    if p.poll() is not None:
        fail("batch ended before the first trial completed: rc=%s\n%s" % (p.returncode, p.stderr.read()))
    if time.time() - t0 > 60:
        p.kill()
        fail("no trial completed within 60 s")
    time.sleep(0.005)
p.send_signal(sig)
stdout, stderr = p.communicate(timeout=30)
kept = complete_trials()
print("interrupt_resume: rc=%d, %d trial(s) kept: %s" % (p.returncode, len(kept), kept))
print(stderr.strip().splitlines()[-1] if stderr.strip() else "(no stderr)")
if p.returncode != 128 + sig:
    fail("exit status %d, expected %d\nstdout: %s\nstderr: %s" % (p.returncode, 128 + sig, stdout, stderr))
if "interrupted by SIG" + a.signal not in stderr:
    fail("no 'interrupted by SIG%s' message in stderr: %s" % (a.signal, stderr))
if not 1 <= len(kept) < TOTAL:
    fail("%d complete trials after the interrupt, expected 1..%d" % (len(kept), TOTAL - 1))
leftovers = [d for d in os.listdir(out) if d.startswith(".")]
if leftovers:
    fail("partial trial output left behind: %s" % leftovers)
for d in kept:  # every kept trial is whole: all files listed in input_hash.txt exist
    with open(os.path.join(out, d, "input_hash.txt")) as f:
        names = f.read().split()[1:]
    missing = [n for n in names if not os.path.isfile(os.path.join(out, d, n))]
    if not names or missing:
        fail("trial %s incomplete: missing %s" % (d, missing))

r = subprocess.run(cmd + ["--quiet"], stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, timeout=120)
print(r.stdout.strip())
if r.returncode != 0:
    fail("rerun exit status %d: %s" % (r.returncode, r.stderr))
m = re.search(r"(\d+) trials \((\d+) ok, (\d+) solver-failures, (\d+) skipped, (\d+) failed\)", r.stdout)
if not m:
    fail("cannot parse the rerun summary line: " + r.stdout)
total, ok, solver, skipped, failed = map(int, m.groups())
ok += solver  # trials that ran; solver failures are counted apart (none expected with reserves)
if (total, ok, skipped, failed) != (TOTAL, TOTAL - len(kept), len(kept), 0):
    fail("rerun: %d total, %d ok, %d skipped, %d failed; expected %d, %d, %d, 0"
         % (total, ok, skipped, failed, TOTAL, TOTAL - len(kept), len(kept)))
if len(complete_trials()) != TOTAL:
    fail("after the rerun %d complete trials, expected %d" % (len(complete_trials()), TOTAL))
print("interrupt_resume: OK (resumed %d of %d)" % (len(kept), TOTAL))
