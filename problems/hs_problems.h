// Twelve Hock–Schittkowski test problems with known optima (problems/data/hs/HS_TABLE.md).
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "core/problem.h"

namespace suspopt {

// A Hock–Schittkowski problem: scalar objective, bounds, linear and nonlinear constraints
// lower ≤ c(x) ≤ upper, exact gradients and Jacobians by automatic differentiation.
class HsProblem : public Problem {
 public:
  virtual double f_star() const = 0;
  virtual Eigen::VectorXd x_star() const = 0;
  bool has_derivatives() const override { return true; }
};

// "HS6", "HS14", "HS21", "HS24", "HS28", "HS35", "HS38", "HS43", "HS48", "HS51", "HS71", "HS76".
const std::vector<std::string>& HsProblemNames();
// Throws InputError for an unknown name.
std::unique_ptr<HsProblem> MakeHsProblem(const std::string& name);

// |f − f*| / |f*|, or |f − f*| where f* = 0.
double HsObjectiveError(const HsProblem& problem, double f);

}  // namespace suspopt
