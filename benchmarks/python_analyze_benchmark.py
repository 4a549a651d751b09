#!/usr/bin/env python3
"""Times the Python module's analyze() of an example, the call sweep_benchmark's
AnalyzeTravelColumns/paper_3link times in C++ (docs/performance.md "Python").

    PYTHONPATH=build/python python3 benchmarks/python_analyze_benchmark.py [EXAMPLE]

Prints the median and the range of 10 repetitions of 50 calls each, microseconds per call.
--benchmark_list_tests=true lists what it would time, as a Google Benchmark program does.
"""
import argparse
import pathlib
import statistics
import timeit

import suspopt

parser = argparse.ArgumentParser()
parser.add_argument("example", nargs="?", default="paper_3link_rear.yaml")
parser.add_argument("--benchmark_list_tests", default="false")
arguments = parser.parse_args()
root = pathlib.Path(__file__).resolve().parent.parent
example = arguments.example
if arguments.benchmark_list_tests == "true":
    print(f"analyze/{example}")
    raise SystemExit(0)
mechanism = suspopt.load(str(root / "examples" / example))
mechanism.analyze(as_frame=False)  # warm up
calls = 50
times = [t / calls * 1e6 for t in
         timeit.repeat(lambda: mechanism.analyze(as_frame=False), number=calls, repeat=10)]
print(f"analyze/{example}: median {statistics.median(times):.0f} us, "
      f"range {min(times):.0f}-{max(times):.0f} us per call ({calls} calls x 10)")
