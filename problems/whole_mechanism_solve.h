// The whole-mechanism problem solved: by one solver in stages (a robust loss after least squares,
// constraints only where the result breaks them), and from random starts inside the envelopes.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "core/kinematics/mechanism.h"
#include "core/kinematics/newton_sweep.h"
#include "core/opt/solver.h"
#include "problems/whole_mechanism_problem.h"

namespace suspopt {

// A solve of the whole-mechanism problem by one solver, in stages: with a robust loss, first
// without it and then with it from the least-squares result (from far off a robust loss, which
// grows only linearly, can settle in another basin: measured on the noisy identification fits,
// where a direct Huber fit of the paper's case ended at 23 σ from the true curves and the staged
// one at 0.7 σ). With spec.with_constraints, the stages run without the constraints, and only a
// result that violates them is followed by a constrained solve from the spec's start (measured:
// Ipopt with the inactive joint-distance rows took 1000 iterations where it needs 519 without).
// `joints` are the last stage's, empty when it returned no usable parameters.
struct WholeMechanismSolve {
  std::vector<SolverSummary> stages;
  std::vector<std::string> stage_names;  // "least_squares", "robust", "constrained"
  std::vector<Vec3> joints;
  const SolverSummary& final() const { return stages.back(); }
};
WholeMechanismSolve SolveWholeMechanism(const Mechanism& mechanism, const WholeMechanismSpec& spec,
                                        const Solver& solver);

// `count` random starts for the whole-mechanism problem: every chassis joint drawn uniformly in
// its envelope (a box of ±limits::kDefaultEnvelopeHalfWidthMm around it where the envelope is
// unbounded), redrawn until the design is a valid mechanism that assembles over its travel (at
// most 100 draws per start; a start that found none is left out). The same seed gives the same
// starts.
std::vector<std::vector<Vec3>> RandomStarts(const Mechanism& mechanism, int count,
                                            std::uint64_t seed, const NewtonOptions& newton = {});

}  // namespace suspopt
