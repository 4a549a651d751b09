#!/usr/bin/env python3
"""Sweeps a mechanism from Python (docs/python.md) and prints, for the paper's four criteria, the
largest variation over the travel and where it is reached.

    PYTHONPATH=build/python python3 examples/python/sweep.py [MECHANISM.yaml]
"""
import sys

import suspopt

path = sys.argv[1] if len(sys.argv) > 1 else "examples/paper_3link_rear.yaml"
try:
    mechanism = suspopt.load(path)
    curves = mechanism.analyze(as_frame=False)
except (suspopt.InputError, suspopt.SweepError) as error:
    sys.exit(f"sweep.py: {error}")

travel = curves["travel_mm"]
print(f"{mechanism.name}: {len(travel)} positions, {travel[0]:g} to {travel[-1]:g} mm")
for name in ("d_track_mm", "d_wheelbase_mm", "d_toe_deg", "d_camber_deg"):
    values = curves[name]
    worst = abs(values).argmax()
    print(f"  {name:15s} {values[worst]:+9.3f} at {travel[worst]:+6.1f} mm")
