// First-order (KKT) optimality of a point, whatever solver reached it: the stationarity error of
// the Lagrangian with the multipliers that fit best, so that runs of solvers that report no
// multipliers (NLopt, Ceres) are measured as those that do (Ipopt).
#pragma once

#include <Eigen/Core>

#include "core/opt/problem.h"

namespace suspopt {

// The largest component of ∇f(x) − Σ λ_i ∇a_i(x), minimised over the multipliers λ of the
// constraints and bounds active at x, each of the sign the KKT conditions give it (an active
// lower bound or lower constraint bound pushes up, λ ≥ 0; an upper one pushes down; an equality's
// is free): a bound-constrained linear least-squares problem, solved exactly by Lawson and
// Hanson's active-set method. A bound or constraint bound is active within 1e-6 (relative to
// max(1, |bound|)), the feasibility tolerance of the histories. With bounds alone this is the
// projected gradient's largest component; with nothing active, |∇f|∞. Constraint violation is not
// part of it (SolverSummary::constraint_violation says that). NaN for a problem without
// derivatives, or when the objective's gradient or the constraints' Jacobian cannot be evaluated
// at x (or is not finite). Makes one gradient and one constraint-Jacobian evaluation.
double FirstOrderError(const Problem& problem, const Eigen::VectorXd& x);

}  // namespace suspopt
