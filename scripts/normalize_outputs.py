#!/usr/bin/env python3
"""Prints `sha256  relative/path` for every file under a folder written by
scripts/output_hashes.sh, after removing what legitimately differs between two
runs: wall/CPU timings, real-time factors, absolute paths of the work folder.
Logs and HTML pages are skipped (see output_hashes.sh)."""
import hashlib, json, os, re, sys

root = os.path.abspath(sys.argv[1])
# JSON keys whose values are timings (never results); the dropped keys are
# listed on stderr so that a reader can check nothing else goes.
TIMING_KEY = re.compile(r'(^|_)(wall|cpu|seconds|elapsed|timings?|ms)(_|$)|^(real_time_factor|wrap_share|time_s)$')
dropped = set()


def scrub(v, key=""):
    if isinstance(v, dict):
        out = {}
        for k, x in v.items():
            if TIMING_KEY.search(k):
                dropped.add(k)
            else:
                out[k] = scrub(x, k)
        return out
    if isinstance(v, list):
        if key == "history":  # calibration.json: [iteration, cost, evaluations, time]
            dropped.add("history[][3]")
            return [x[:3] if isinstance(x, list) else scrub(x) for x in v]
        return [scrub(x) for x in v]
    return v


def normalize(path, data):
    text = data.decode("utf-8", "replace").replace(root, "<W>")
    if path.endswith(".json"):
        try:
            return json.dumps(scrub(json.loads(text)), sort_keys=True).encode()
        except ValueError:
            pass
    if path.endswith(".csv"):
        lines = text.split("\n")
        if lines and lines[0]:
            hdr = lines[0].split(",")
            drop = [i for i, h in enumerate(hdr) if h in ("wall_s", "time_s", "cpu_s") or
                    (h == "time" and "cost" in hdr)]  # cost_history.csv: wall time column
            if drop:
                lines = [",".join(c for i, c in enumerate(l.split(",")) if i not in drop) for l in lines]
        text = "\n".join(lines)
    if path.endswith(".md"):  # markdown tables: blank the columns headed "... [s]"
        out, cols = [], []
        for l in text.split("\n"):
            cells = l.split("|")
            if l.startswith("| ") and any("[s]" in c for c in cells):
                cols = [i for i, c in enumerate(cells) if "[s]" in c]
            elif not l.startswith("|"):
                cols = []
            out.append("|".join("t" if i in cols else c for i, c in enumerate(cells)))
        text = "\n".join(out)
    return text.encode()


for dirpath, _, files in sorted(os.walk(root)):
    for f in sorted(files):
        # Logs are not outputs; pages are rendered from the JSON (with its
        # timings): output_hashes.sh compares them by re-rendering.
        if f.endswith((".log", ".html")):
            continue
        p = os.path.join(dirpath, f)
        with open(p, "rb") as fh:
            h = hashlib.sha256(normalize(p, fh.read())).hexdigest()
        print(h, os.path.relpath(p, root))
print("normalize_outputs: dropped keys " + ", ".join(sorted(dropped)), file=sys.stderr)
