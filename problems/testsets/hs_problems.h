// 42 Hock–Schittkowski test problems with known optima (W. Hock and K. Schittkowski, "Test
// examples for nonlinear programming codes", 1981; the first twelve also in
// problems/data/hs/HS_TABLE.md).
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "core/common/error.h"
#include "core/opt/problem.h"

namespace suspopt {

// A Hock–Schittkowski problem: scalar objective, bounds, linear and nonlinear constraints
// lower ≤ c(x) ≤ upper, exact gradients and Jacobians by automatic differentiation.
class HsProblem : public Problem {
 public:
  virtual double f_star() const = 0;
  virtual Eigen::VectorXd x_star() const = 0;
  bool has_derivatives() const override { return true; }
};

// "HS1" ... "HS76" in numerical order.
const std::vector<std::string>& HsProblemNames();
// Throws InputError for an unknown name.
std::unique_ptr<HsProblem> MakeHsProblem(const std::string& name);

// |f − f*| / |f*|, or |f − f*| where f* = 0.
double HsObjectiveError(const HsProblem& problem, double f);

}  // namespace suspopt
