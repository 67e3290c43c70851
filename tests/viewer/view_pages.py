#!/usr/bin/env python3
"""`sinew view` pages in headless Chromium (ctest, tests/viewer/CMakeLists.txt).

  view_pages.py KIND SINEW CHECK_PAGE DATA_DIR [--screenshot PNG]
      KIND: id | simulate-model | batch-trial. Makes a small result folder of
      that kind with SINEW, writes its page with `sinew view` and loads it with
      scripts/check_page.py: no console error, three.js rendered (draw calls > 0),
      and the page's frame count equal to the folder's (summary.json frames, or
      the rows of states.sto).
"""
import json
import os
import shutil
import subprocess
import sys
import tempfile


def fail(msg):
    print("view_pages: FAIL: " + msg, file=sys.stderr)
    sys.exit(1)


def sh(cmd):
    r = subprocess.run(cmd, capture_output=True, text=True)
    if r.returncode != 0:
        fail("%s exited %d: %s" % (" ".join(cmd), r.returncode, r.stderr[-2000:]))
    return r.stdout


def sto_rows(path):
    with open(path) as f:
        lines = f.read().splitlines()
    head = next(i for i, l in enumerate(lines) if l.strip().lower() == "endheader")
    return len([l for l in lines[head + 2:] if l.strip()])


def main():
    kind, sinew, check, data = sys.argv[1:5]
    opts = dict(zip(sys.argv[5::2], sys.argv[6::2]))
    arm = os.path.join(data, "arm26")
    tmp = tempfile.mkdtemp(prefix="sinew-view-%s-" % kind)
    expect = ["kind=" + kind, "rendered=true"]
    if kind == "id":
        out = os.path.join(tmp, "id")
        sh([sinew, "id", "--model", os.path.join(arm, "arm26.osim"), "--motion",
            os.path.join(arm, "arm26_InverseKinematics.mot"), "--start", "0.2", "--end", "0.6", "--out", out])
        frames = json.load(open(os.path.join(out, "summary.json")))["frames"]
        expect += ["muscles=6", "reactions=3", "colour_by=activation"]
    elif kind == "simulate-model":
        out = os.path.join(tmp, "forward")
        sh([sinew, "simulate", "--model", os.path.join(arm, "arm26.osim"), "--controls",
            os.path.join(arm, "reference-opensim-tutorial/StaticOptimization/PhysiologicalResults/"
                         "arm26_StaticOptimization_controls.xml"),
            "--initial-states", os.path.join(arm, "arm26_InitialStates.sto"), "--end", "0.1", "--out", out])
        if not os.path.exists(os.path.join(out, "summary.json")):
            fail("sinew simulate --model wrote no summary.json (naming the model) into " + out)
        frames = sto_rows(os.path.join(out, "states.sto"))
        expect += ["muscles=6", "colour_by=activation"]
    elif kind == "batch-trial":
        trial = "shm40_el010_090_f100"
        manifest = os.path.join(tmp, "manifest.csv")
        with open(manifest, "w") as f:
            f.write("trial,model,motion,reserves,start,end,lowpass,criterion,exponent\n")
            f.write("%s,%s,%s,%s,0.2,0.5,6,physiological,2\n" % (
                trial, os.path.join(arm, "arm26.osim"), os.path.join(arm, "batch", trial + ".mot"),
                os.path.join(arm, "arm26_Reserve_Actuators.xml")))
        sh([sinew, "batch", "--manifest", manifest, "--out", os.path.join(tmp, "batch"), "--jobs", "1"])
        out = os.path.join(tmp, "batch", trial)
        frames = json.load(open(os.path.join(out, "summary.json")))["frames"]
        expect += ["muscles=6", "reactions=3"]
    else:
        fail("unknown kind " + kind)
    print(sh([sinew, "view", out]).strip())
    page = os.path.join(out, "view.html")
    cmd = [sys.executable, check, page, "--expect", "frames=%d" % frames]
    for e in expect:
        cmd += ["--expect", e]
    if "--screenshot" in opts:
        cmd += ["--screenshot", opts["--screenshot"], "--size", "1280x800"]
    r = subprocess.run(cmd, capture_output=True, text=True)
    print(r.stdout + r.stderr)
    if r.returncode != 0:
        fail("check_page failed on " + page)
    print("view_pages: OK: %s page, %d frames" % (kind, frames))
    shutil.rmtree(tmp, ignore_errors=True)


if __name__ == "__main__":
    main()
