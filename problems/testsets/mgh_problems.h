// The 35 Moré–Garbow–Hillstrom test functions (J. J. Moré, B. S. Garbow and K. E. Hillstrom,
// "Testing unconstrained optimization software", ACM TOMS 7(1), 1981, algorithm 566) as
// unconstrained least-squares problems.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "core/common/error.h"
#include "core/opt/problem.h"

namespace suspopt {

// One MGH function with its standard dimensions (the variable-dimension ones at the sizes the
// paper tabulates a minimum for), from the standard start x₀ scaled by 1, 10 or 100. Residuals
// as in the paper (f = Σ r² there, ½ Σ r² here), exact Jacobian by automatic differentiation.
class MghProblem : public Problem {
 public:
  // The paper's number (1–35), short name and the known minimum of Σ r² (the global one where
  // the paper gives several).
  virtual int number() const = 0;
  virtual std::string short_name() const = 0;
  virtual double f_star() const = 0;
  virtual double start_scale() const = 0;
  bool has_derivatives() const override { return true; }
};

// "rosenbrock", "freudenstein_roth", ..., "chebyquad": the 35 in the paper's order.
const std::vector<std::string>& MghProblemNames();
// Throws InputError for an unknown name or a scale other than 1, 10 or 100.
std::unique_ptr<MghProblem> MakeMghProblem(const std::string& name, double start_scale = 1.0);

// |Σ r² − f*| / max(1, f*): the quality of a result (2 × the solvers' cost is Σ r²).
double MghObjectiveError(const MghProblem& problem, double sum_of_squares);

}  // namespace suspopt
