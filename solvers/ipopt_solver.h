// Ipopt (interior point) for problems with bounds and linear or nonlinear constraints.
#pragma once

#include "core/solver.h"

namespace suspopt {

struct IpoptOptions {
  int max_iterations = 500;
  double tolerance = 1e-10;
  double constraint_tolerance = 1e-9;
};

// Solves with Ipopt 3.11 + MUMPS, exact first derivatives and a limited-memory (L-BFGS) Hessian.
// MUMPS is not thread-safe: every solve in the process is serialised by a mutex. ipopt.opt files
// are ignored. Exceptions inside Ipopt and its error returns become a failed status. Declines
// problems without exact derivatives.
class IpoptSolver final : public Solver {
 public:
  explicit IpoptSolver(IpoptOptions options = {}) : options_(options) {}
  std::string name() const override { return "ipopt"; }
  std::string Unsupported(const Problem& problem) const override;
  bool handles_constraints() const override { return true; }
  SolverSummary Solve(const Problem& problem) const override;
  nlohmann::json options() const override;

 private:
  IpoptOptions options_;
};

}  // namespace suspopt
