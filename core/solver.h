// The solver interface and the record every solve returns (in the spirit of Ceres'
// Solver::Summary).
#pragma once

#include <Eigen/Core>
#include <limits>
#include <nlohmann/json_fwd.hpp>
#include <string>

#include "core/problem.h"

namespace suspopt {

enum class SolverStatus {
  kConverged,         // the solver's convergence test passed
  kIterationLimit,    // stopped at the iteration or evaluation limit
  kInfeasible,        // no point satisfies the constraints (as far as the solver can tell)
  kNumericalFailure,  // NaN, a failed evaluation or a breakdown of the method
  kUnsupported,       // the solver does not handle this kind of problem; nothing was run
  kFailed,            // any other failure, including an exception or crash inside the solver
};

std::string ToString(SolverStatus status);

// A complete record of one solve.
struct SolverSummary {
  std::string solver;
  std::string problem;
  SolverStatus status = SolverStatus::kFailed;
  std::string message;  // why it stopped, in the solver's words
  Eigen::VectorXd parameters;
  double initial_cost = std::numeric_limits<double>::quiet_NaN();
  double final_cost = std::numeric_limits<double>::quiet_NaN();
  double constraint_violation = 0.0;  // max violation of bounds and constraints at `parameters`
  int iterations = 0;
  int residual_evaluations = 0;  // residual or objective evaluations
  int jacobian_evaluations = 0;  // derivative evaluations
  double wall_time_s = 0.0;

  bool converged() const { return status == SolverStatus::kConverged; }
  // One line for people: "ceres on fit:lower_arm.front: converged, cost 1.2e-12 → ..., 7
  // iterations".
  std::string BriefReport() const;
};

nlohmann::json ToJson(const SolverSummary& summary);
// The inverse of ToJson (null numbers read as NaN). Throws nlohmann::json exceptions on a
// malformed record.
SolverSummary SolverSummaryFromJson(const nlohmann::json& json);

class Solver;

// The record a solve starts from: solver and problem named and, when `solver` declines `problem`,
// status kUnsupported with the reason (the adapter then returns it without running).
SolverSummary StartSummary(const Solver& solver, const Problem& problem);

// A solver adapter. Adapters are immutable after construction and hold their options.
class Solver {
 public:
  virtual ~Solver() = default;

  virtual std::string name() const = 0;
  // Empty when this solver can solve `problem`; otherwise the reason it cannot (for example "the
  // linearized least squares solves chassis-joint fits only").
  virtual std::string Unsupported(const Problem& problem) const = 0;
  // True when the solver enforces general (linear or nonlinear) constraints.
  virtual bool handles_constraints() const = 0;
  // Solves `problem` from problem.start(). Never throws for a failure of the solve: the status
  // and message say what happened; an unsupported problem returns kUnsupported without running.
  virtual SolverSummary Solve(const Problem& problem) const = 0;
  // The options in force, for reports.
  virtual nlohmann::json options() const = 0;
};

}  // namespace suspopt
