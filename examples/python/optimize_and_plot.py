#!/usr/bin/env python3
"""Loads an example, sweeps it, optimises it towards a camber gain and plots the paper's four
curves before and after with matplotlib (docs/python.md).

    PYTHONPATH=build/python python3 examples/python/optimize_and_plot.py \
        [MECHANISM.yaml] [OUT.png]

Prints the deviation before and after and where the figure went.
"""
import sys

import matplotlib

matplotlib.use("Agg")  # files only: no display needed
import matplotlib.pyplot as plt  # noqa: E402

import suspopt  # noqa: E402

path = sys.argv[1] if len(sys.argv) > 1 else "examples/double_wishbone_front.yaml"
out = sys.argv[2] if len(sys.argv) > 2 else "optimized.png"
try:
    initial = suspopt.load(path)
    before = initial.analyze(as_frame=False)
    # A camber gain of -0.02 deg per mm of bump; track, wheelbase and toe held at their curves.
    result = suspopt.optimize(initial, solvers=["ceres"], gradients={"camber": -0.02})
    if result.mechanism is None:
        sys.exit(f"optimize_and_plot.py: {result.failure}")
    after = result.mechanism.analyze(as_frame=False)
except (suspopt.InputError, suspopt.SweepError) as error:
    sys.exit(f"optimize_and_plot.py: {error}")

figure, axes = plt.subplots(2, 2, figsize=(9, 7), sharex=True)
for axis, (column, label) in zip(axes.flat, [("d_track_mm", "track change [mm]"),
                                             ("d_wheelbase_mm", "wheelbase change [mm]"),
                                             ("d_toe_deg", "toe change [deg]"),
                                             ("d_camber_deg", "camber change [deg]")]):
    axis.plot(before["travel_mm"], before[column], label="initial")
    axis.plot(after["travel_mm"], after[column], label="optimised")
    axis.set_ylabel(label)
    axis.grid(True, alpha=0.3)
for axis in axes[1]:
    axis.set_xlabel("wheel travel [mm] (+ = bump)")
axes[0][0].legend()
figure.suptitle(f"{initial.name}: camber gain -0.02 deg/mm ({result.status})")
figure.tight_layout()
figure.savefig(out, dpi=100)
print(f"{initial.name}: weighted RMS deviation {result.initial_deviation:.3f} -> "
      f"{result.deviation:.4f} ({result.status})")
print(f"wrote {out}")
