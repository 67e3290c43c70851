#!/usr/bin/env python3
"""sinew.Model.moment_arms(q) for 1,000 arm26 frames: Python vs the same work in C++.

Times m.moment_arms(q) (median of --reps calls) and, given --cpp (the
sinew_python_moment_arms_bench executable, built next to the package), runs
the Google Benchmark of the same loop in C++ and prints both and their ratio
(issue 22 target: Python <= 2x C++).

    PYTHONPATH=build-X/python /usr/bin/python3 python/bench/moment_arms_bench.py \\
        --cpp build-X/python/sinew_python_moment_arms_bench
"""
import argparse
import json
import statistics
import subprocess
import time

import numpy as np

import sinew

FRAMES = 1000


def sweep(model, frames):
    """The C++ benchmark's frames: lo + (hi - lo) (0.5 + 0.4 sin(2 pi s + j)), s = k / (frames - 1)."""
    lo, hi = model.coordinate_ranges[:, 0], model.coordinate_ranges[:, 1]
    s = (np.arange(frames) / (frames - 1))[:, None]
    j = np.arange(len(model.coordinates))[None, :]
    return lo + (hi - lo) * (0.5 + 0.4 * np.sin(2 * np.pi * s + j))


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--reps", type=int, default=15, help="timed calls (median reported)")
    ap.add_argument("--cpp", help="path of sinew_python_moment_arms_bench (C++ side)")
    ap.add_argument("--cpp-min-time", default="1.0", help="Google Benchmark --benchmark_min_time [s]")
    args = ap.parse_args()

    m = sinew.Model(sinew.data_path("arm26/arm26.osim"))
    q = sweep(m, FRAMES)
    R = m.moment_arms(q)  # warm-up: the workspace is built here
    assert R.shape == (FRAMES, len(m.coordinates), len(m.muscles))
    times = []
    for _ in range(args.reps):
        t0 = time.perf_counter()
        m.moment_arms(q)
        times.append(time.perf_counter() - t0)
    py_ms = 1e3 * statistics.median(times)
    print(f"python  m.moment_arms(q), q {q.shape}: {py_ms:.2f} ms per call "
          f"({1e3 * py_ms / FRAMES:.1f} us/frame), median of {args.reps}")
    if args.cpp:
        out = subprocess.run([args.cpp, "--benchmark_format=json", f"--benchmark_min_time={args.cpp_min_time}"],
                             check=True, capture_output=True, text=True).stdout
        b = json.loads(out)["benchmarks"][0]
        unit = {"ms": 1.0, "us": 1e-3, "ns": 1e-6, "s": 1e3}[b["time_unit"]]
        cpp_ms = b["real_time"] * unit
        print(f"c++     same loop ({b['name']}, {b['iterations']} iterations): {cpp_ms:.2f} ms per call "
              f"({1e3 * cpp_ms / FRAMES:.1f} us/frame)")
        print(f"ratio   python / c++ = {py_ms / cpp_ms:.3f} (target <= 2)")


if __name__ == "__main__":
    main()
