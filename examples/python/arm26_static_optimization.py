#!/usr/bin/env python3
"""Static optimization of the OpenSim arm26 tutorial motion, Sinew vs OpenSim.

Runs the `sinew id` pipeline in memory (6 Hz low-pass, physiological SO,
activation exponent 2: the tutorial's setup) on arm26 (the copy with
min_control 0 that OpenSim's tutorial results were made with) and its motion, and plots Sinew's muscle activations against the ones OpenSim stored
(data/arm26/reference-opensim-tutorial/StaticOptimization/PhysiologicalResults)
into a PNG, one panel per muscle, with the RMS difference in each title.

    PYTHONPATH=build/python /usr/bin/python3 examples/python/arm26_static_optimization.py --out arm26_so.png

Exit status 1 if the worst RMS activation difference exceeds 0.025 (the
README's target), so that ctest checks the numbers, not only the drawing.
"""
import argparse
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")  # files only, no display
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

import sinew  # noqa: E402

RMS_TARGET = 0.025  # README "SO vs OpenSim tutorial (physiological)": worst RMS activation


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--out", default="arm26_static_optimization.png", help="PNG to write")
    args = ap.parse_args()

    # arm26 with min_control 0: OpenSim's stored activations go below the bundled
    # model's minimum_activation 0.01 (TRIlong 2e-5), so OpenSim ran that SO with
    # min_control 0 (docs/arm26_model.md §10); this copy of arm26 has it.
    model = sinew.Model(sinew.data_path("arm26/versions/core_Tests_shared_v20303.osim"))
    result = sinew.id(model, motion=sinew.data_path("arm26/arm26_InverseKinematics.mot"), lowpass=6.0)
    ours = result.tables["StaticOptimization_activation"]
    ref = sinew.read_table(sinew.data_path(
        "arm26/reference-opensim-tutorial/StaticOptimization/PhysiologicalResults/"
        "arm26_StaticOptimization_activation.sto"))

    fig, axes = plt.subplots(2, 3, figsize=(12, 6.5), sharex=True, sharey=True)
    worst = 0.0
    for ax, muscle in zip(axes.flat, model.muscles):
        rms = math.sqrt(np.mean((np.interp(ref.time, ours.time, ours[muscle]) - ref[muscle]) ** 2))
        worst = max(worst, rms)
        ax.plot(ref.time, ref[muscle], color="0.6", lw=3, label="OpenSim (stored)")
        ax.plot(ours.time, ours[muscle], color="C0", lw=1.2, label="Sinew")
        ax.set_title(f"{muscle}   RMS {rms:.4f}")
        ax.grid(alpha=0.3)
        print(f"{muscle:9s} RMS activation difference {rms:.5f}")
    for ax in axes[1]:
        ax.set_xlabel("time [s]")
    for ax in axes[:, 0]:
        ax.set_ylabel("activation")
    axes[0, 0].legend(loc="upper left", fontsize=8)
    fig.suptitle(f"arm26 static optimization: Sinew vs OpenSim tutorial ({result.summary['frames']} frames, "
                 f"worst RMS {worst:.4f})")
    fig.tight_layout()
    os.makedirs(os.path.dirname(os.path.abspath(args.out)), exist_ok=True)
    fig.savefig(args.out, dpi=110)
    print(f"worst RMS {worst:.5f} (target <= {RMS_TARGET}); wrote {args.out}")
    return 0 if worst <= RMS_TARGET else 1


if __name__ == "__main__":
    sys.exit(main())
