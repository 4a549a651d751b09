// How well a least-squares fit determines its parameters: the Gauss–Newton covariance of the
// estimate and the directions the data cannot see. What an identification reports beside the
// fitted parameters (docs/optimisation.md "Identification from measured curves").
#pragma once

#include <Eigen/Core>
#include <optional>

#include "core/opt/problem.h"

namespace suspopt {

struct ParameterCovariance {
  // s² V Σ⁺² Vᵀ over the directions the Jacobian determines (J = U Σ Vᵀ): the covariance of the
  // estimate when the residuals are independent with a common variance, estimated as
  // s² = ‖r‖² / (m − n). In the parameters' units squared.
  Eigen::MatrixXd covariance;
  // √diag(covariance); infinity for a parameter with a component along an undetermined
  // direction (one the Jacobian maps to nothing), whose value the data do not fix.
  Eigen::VectorXd standard_errors;
  Eigen::VectorXd singular_values;  // of J, descending
  int rank = 0;                     // singular values above 1e-10 of the largest
  double residual_variance = 0.0;   // s², in the residuals' units squared
  int degrees_of_freedom = 0;       // m − n
  // σ_max / σ_min of J (infinity when rank < n): how far apart the best and worst determined
  // directions are.
  double condition_number = 0.0;
  // The right singular vector of the smallest singular value: the combination of parameters the
  // data determine worst (unit length, its largest component positive).
  Eigen::VectorXd weakest_direction;
};

// Of the least-squares problem `problem` (residual_count() > 0, with derivatives) at `x`, its
// residuals and Jacobian as the problem poses them (a robust loss applied as a change of residual
// makes this the covariance of the Gauss–Newton model of the robust cost). Needs more residuals
// than parameters (m > n). Returns nullopt when the problem has no residuals or no derivatives,
// m ≤ n, x has the wrong size, or the problem cannot evaluate its residuals and Jacobian at x (or
// they are not finite). Makes one residual-and-Jacobian evaluation; never throws for a problem
// that does not.
std::optional<ParameterCovariance> LeastSquaresCovariance(const Problem& problem,
                                                          const Eigen::VectorXd& x);

}  // namespace suspopt
