// Moré–Wild data profiles (J. J. Moré and S. M. Wild, "Benchmarking derivative-free optimization
// algorithms", SIAM J. Optim. 20(1), 2009).
#pragma once

#include <string>
#include <vector>

#include "benchmarks/bench_case.h"

namespace suspopt::bench {

// For one solver and tolerance τ: per case, the function evaluations it needed to pass the
// convergence test f(x₀) − f ≥ (1 − τ)(f(x₀) − f_L), in units of n + 1 (n the case's
// parameters; infinity when it never passed, did not apply or did not run). f(x₀) is the
// projected start's cost, the same for every solver; f_L the best cost any solver reached on the
// case (the last point of the best history). The profile at κ is the fraction of cases with a
// value ≤ κ.
struct DataProfileCurve {
  std::string solver;
  double tau = 0.0;
  std::vector<double> simplex_gradients;  // ascending, one per case; infinity when not solved
};

// The data profiles of `runs` (one suite), for each τ and every solver that ran at least one of
// its cases. Counted cases: those with a history and f(x₀) − f_L > 0 (where no solver improved on
// the start, the test is void). Returns nothing when no run has a history.
std::vector<DataProfileCurve> DataProfiles(const std::vector<RunRecord>& runs,
                                           const std::vector<double>& taus = {1e-1, 1e-3, 1e-5});

}  // namespace suspopt::bench
