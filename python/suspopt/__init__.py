"""suspopt: kinematic design of car wheel suspensions (docs/python.md).

    import suspopt
    mech = suspopt.load("examples/paper_3link_rear.yaml")
    curves = mech.analyze()            # the columns of `suspopt analyze --out`
    curves["d_toe_deg"]                # numpy arrays, one value per position
"""

from ._suspopt import (Axle, AxleOptimizeResult, BenchResult, IdentifyResult, InputError, Mechanism, OptimizeResult, OutputError,
                       ParetoResult, Problem, SolveResult, SweepError, SynthesisResult, identify,
                       bench, load, load_axle, optimize, optimize_axle, pareto, solve, solver_names, synthesize)

__version__ = "@PROJECT_VERSION@"
__all__ = ["Axle", "AxleOptimizeResult", "BenchResult", "IdentifyResult", "InputError", "Mechanism", "OptimizeResult", "OutputError",
           "ParetoResult", "Problem", "SolveResult", "SweepError", "SynthesisResult", "bench", "identify",
           "load", "load_axle", "optimize", "optimize_axle", "pareto", "solve", "solver_names", "synthesize"]
