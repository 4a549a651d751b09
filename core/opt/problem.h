// The problem interface of the optimisation framework (pagmo's shape: a small required core,
// optional capabilities detected by the solvers).
#pragma once

#include <Eigen/Core>
#include <string>

namespace suspopt {

// A nonlinear optimisation problem: minimise f(x) subject to
//   lower_bounds ≤ x ≤ upper_bounds  and  constraint_lower ≤ c(x) ≤ constraint_upper.
//
// Required: name(), parameter_count(), start() and the objective, given either as residuals (least
// squares: f = ½‖r(x)‖², residual_count() > 0, override Residuals) or as a scalar (override
// Objective). Everything else is optional with the defaults below: no exact derivatives, no bounds,
// no constraints.
//
// Arrays are plain, contiguous and caller-owned: x has parameter_count() entries; Jacobians are
// row-major (one row per residual or constraint). A problem is immutable and may be evaluated from
// several threads at once. Solvers count evaluations; problems do not.
class Problem {
 public:
  virtual ~Problem() = default;

  virtual std::string name() const = 0;
  virtual int parameter_count() const = 0;
  virtual Eigen::VectorXd start() const = 0;

  // Least-squares form; 0 when the problem has a scalar objective only.
  virtual int residual_count() const { return 0; }
  // Fills r(x) and, when `jacobian` is not null, ∂r/∂x (residual_count() × parameter_count()).
  // `jacobian` is only passed when has_derivatives(). Returns false when x lies outside the
  // problem's domain; the solver then rejects the step. Default: false (no residuals).
  virtual bool Residuals(const double* x, double* residuals, double* jacobian) const;

  // f(x) and, when `gradient` is not null, ∇f(x). Default: ½‖r(x)‖² and Jᵀr from Residuals.
  virtual bool Objective(const double* x, double* value, double* gradient) const;

  // True when the derivative outputs of Residuals, Objective and Constraints are filled exactly
  // (analytic or automatic differentiation).
  virtual bool has_derivatives() const { return false; }

  // Parameter bounds; ±infinity where unbounded. Default: unbounded.
  virtual Eigen::VectorXd lower_bounds() const;
  virtual Eigen::VectorXd upper_bounds() const;

  // General constraints; equal lower and upper bounds make an equality.
  virtual int constraint_count() const { return 0; }
  virtual Eigen::VectorXd constraint_lower() const { return {}; }
  virtual Eigen::VectorXd constraint_upper() const { return {}; }
  // Fills c(x) and, when `jacobian` is not null, ∂c/∂x (constraint_count() × parameter_count()).
  virtual bool Constraints(const double* x, double* values, double* jacobian) const;
  // True when constraint i is linear in x; solvers may exploit it.
  virtual bool constraint_is_linear(int /*i*/) const { return false; }

  // Optional second derivatives: the Hessian of the Lagrangian
  //   objective_factor ∇²f(x) + Σ_i multipliers[i] ∇²c_i(x),
  // dense and row-major (parameter_count()²); solvers read the lower triangle. Default: none.
  virtual bool has_hessian() const { return false; }
  virtual bool LagrangianHessian(const double* /*x*/, double /*objective_factor*/,
                                 const double* /*multipliers*/, double* /*hessian*/) const {
    return false;
  }

  // Derived facts, for solvers deciding whether they apply.
  bool is_least_squares() const { return residual_count() > 0; }
  bool has_bounds() const;
  bool has_constraints() const { return constraint_count() > 0; }
};

// Largest violation of the bounds and constraints at x (0 when feasible).
double ConstraintViolation(const Problem& problem, const Eigen::VectorXd& x);

}  // namespace suspopt
