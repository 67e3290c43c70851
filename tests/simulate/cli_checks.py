#!/usr/bin/env python3
"""CLI checks of `sinew simulate` / `sinew view` (ctest, tests/simulate/CMakeLists.txt).

  cli_checks.py view SINEW SCENE CHECK_PAGE [--end T] [--surfaces S] [--screenshot PNG]
      simulates SCENE for T s, writes the viewer page and loads it in headless
      Chromium (scripts/check_page.py): no console errors, and the page's own
      report must count the frames summary.json says were written.
  cli_checks.py signal SINEW SCENE INT|TERM
      starts a long run, sends the signal once it is integrating, and checks
      the stop: exit status 128 + signal, a message on stderr, summary.json
      "interrupted": true, states.sto / cables.sto complete with as many rows
      as output frames, paths.json with as many frames, no temporary files.
"""
import json
import os
import shutil
import signal
import subprocess
import sys
import tempfile
import time


def fail(msg):
    print("cli_checks: FAIL: " + msg, file=sys.stderr)
    sys.exit(1)


def sto_rows(path):
    with open(path) as f:
        lines = f.read().splitlines()
    head = next(i for i, l in enumerate(lines) if l.strip().lower() == "endheader")
    n_rows = int(next(l for l in lines if l.startswith("nRows=")).split("=")[1])
    data = [l for l in lines[head + 2:] if l.strip()]
    if len(data) != n_rows:
        fail("%s: nRows=%d but %d data rows" % (path, n_rows, len(data)))
    width = len(lines[head + 1].split("\t"))
    for l in data:
        if len(l.split("\t")) != width:
            fail("%s: a row with %d fields, header has %d" % (path, len(l.split("\t")), width))
    return n_rows


def view(args):
    sinew, scene, check = args[0], args[1], args[2]
    opts = dict(zip(args[3::2], args[4::2]))
    out = tempfile.mkdtemp(prefix="sinew-view-")
    cmd = [sinew, "simulate", scene, "--out", out, "--end", opts.get("--end", "0.4")]
    r = subprocess.run(cmd, capture_output=True, text=True)
    print(r.stdout)
    if r.returncode != 0:
        fail("simulate failed: " + r.stderr)
    frames = json.load(open(os.path.join(out, "summary.json")))["output_frames"]
    r = subprocess.run([sinew, "view", out], capture_output=True, text=True)
    if r.returncode != 0:
        fail("view failed: " + r.stderr)
    page = os.path.join(out, "view.html")
    cmd = [sys.executable, check, page, "--expect", "frames=%d" % frames, "--expect", "cables=1"]
    if "--surfaces" in opts:
        cmd += ["--expect", "surfaces=" + opts["--surfaces"]]
    if "--screenshot" in opts:
        cmd += ["--screenshot", opts["--screenshot"], "--size", "1200x800"]
    r = subprocess.run(cmd, capture_output=True, text=True)
    print(r.stdout + r.stderr)
    if r.returncode != 0:
        fail("check_page failed")
    print("cli_checks: OK: %d frames shown" % frames)
    shutil.rmtree(out, ignore_errors=True)


def stop(args):
    sinew, scene, name = args[0], args[1], args[2]
    sig = {"INT": signal.SIGINT, "TERM": signal.SIGTERM}[name]
    out = tempfile.mkdtemp(prefix="sinew-stop-")
    p = subprocess.Popen([sinew, "simulate", scene, "--out", out, "--end", "1000"],
                         stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    time.sleep(2.0)
    if p.poll() is not None:
        fail("the run ended before the signal (status %s): %s" % (p.returncode, p.stderr.read()))
    p.send_signal(sig)
    try:
        so, se = p.communicate(timeout=60)
    except subprocess.TimeoutExpired:
        p.kill()
        fail("no stop within 60 s of the signal")
    print(so + se)
    if p.returncode != 128 + int(sig):
        fail("exit status %d, expected %d" % (p.returncode, 128 + int(sig)))
    if "interrupted by SIG" + name not in se:
        fail("no 'interrupted by SIG%s' message on stderr" % name)
    left = [f for f in os.listdir(out) if ".tmp" in f]
    if left:
        fail("temporary files left: %s" % left)
    summary = json.load(open(os.path.join(out, "summary.json")))
    if summary.get("interrupted") is not True:
        fail("summary.json: interrupted is not true")
    frames = summary["output_frames"]
    # >= 1: the handler is installed before set-up, so a signal that arrives
    # before the first step (slow machine, sanitizers) stops at the initial frame.
    if frames < 1:
        fail("implausible frame count %d" % frames)
    for f in ("states.sto", "cables.sto"):
        if sto_rows(os.path.join(out, f)) != frames:
            fail("%s rows != %d output frames" % (f, frames))
    paths = json.load(open(os.path.join(out, "paths.json")))
    if len(paths["frames"]) != frames:
        fail("paths.json has %d frames, summary %d" % (len(paths["frames"]), frames))
    print("cli_checks: OK: stopped by SIG%s after %d frames, outputs complete" % (name, frames))
    shutil.rmtree(out, ignore_errors=True)


if __name__ == "__main__":
    if len(sys.argv) < 5:
        sys.exit(__doc__)
    {"view": view, "signal": stop}[sys.argv[1]](sys.argv[2:])
