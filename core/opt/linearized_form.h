// A problem's own linear least-squares form: what the paper's linearized least squares (eq. 9–22,
// docs/synthesis.md step 5) solves in one step instead of iterating.
#pragma once

#include <Eigen/Core>
#include <limits>
#include <string>

namespace suspopt {

// minimise ‖M Q η − d‖ over η, the minimum-norm solution, with the step y = Q η bounded by
// ‖y‖ ≤ max_step (reached by damping: the smallest λ with σ / (σ² + λ²) in place of 1 / σ).
// Singular values of M Q below rcond × the largest are dropped.
struct LinearSystem {
  Eigen::MatrixXd matrix;  // M: rows × n
  Eigen::VectorXd rhs;     // d: rows
  Eigen::MatrixXd basis;   // Q: n × free, orthonormal columns (the directions y may take)
  double rcond = 0.0;
  double max_step = std::numeric_limits<double>::infinity();
  std::string description;  // what the solve is, the start of its message
};

// Offered by a problem through Problem::linearized_form(). Immutable; may be used from several
// threads at once.
class LinearizedForm {
 public:
  virtual ~LinearizedForm() = default;
  virtual LinearSystem Linearized() const = 0;
  // The problem's parameters for the step y (n values).
  virtual Eigen::VectorXd ParametersForStep(const Eigen::VectorXd& step) const = 0;
};

}  // namespace suspopt
