// Moré–Wild data profiles (J. J. Moré and S. M. Wild, "Benchmarking derivative-free optimization
// algorithms", SIAM J. Optim. 20(1), 2009).
#pragma once

#include <string>
#include <vector>

#include "benchmarks/bench_case.h"

namespace suspopt::bench {

// What a data profile charges a solver for its work until it passes the test.
enum class ProfileCost {
  // Simplex gradients (Moré–Wild's unit): (evaluations + n · derivative evaluations) / (n + 1),
  // a Jacobian or gradient evaluation costing the n evaluations of forward differences, so that
  // an evaluation with its gradient costs one simplex gradient, n + 1 evaluations: the fair
  // measure between derivative-based and derivative-free solvers. (Hessians are not charged.)
  kSimplexGradients,
  // Function evaluations alone, derivatives free: the plain count.
  kEvaluations,
};

// The cost's name in files and figures ("simplex-gradients", "evaluations").
const char* ToString(ProfileCost cost);

// For one solver and tolerance τ: per case, the cost (ProfileCost) it spent until it passed the
// convergence test f(x₀) − f ≥ (1 − τ)(f(x₀) − f_L) (infinity when it never passed, did not
// apply or did not run). f(x₀) is the projected start's cost, the same for every solver; f_L the
// best cost any solver reached on the case (the last point of the best history). The profile at
// κ is the fraction of cases with a cost ≤ κ.
struct DataProfileCurve {
  std::string solver;
  double tau = 0.0;
  std::vector<double> costs;  // ascending, one per case; infinity when not solved
};

// The data profiles of `runs` (one suite), for each τ and every solver that ran at least one of
// its cases. Counted cases: those with a history and f(x₀) − f_L > 0 (where no solver improved on
// the start, the test is void). Returns nothing when no run has a history.
std::vector<DataProfileCurve> DataProfiles(const std::vector<RunRecord>& runs, ProfileCost cost,
                                           const std::vector<double>& taus = {1e-1, 1e-3, 1e-5});

}  // namespace suspopt::bench
