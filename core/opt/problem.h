// The problem interface of the optimisation framework (pagmo's shape: a small required core,
// optional capabilities detected by the solvers).
#pragma once

#include <Eigen/Core>
#include <string>

#include "core/opt/sparsity_pattern.h"

namespace suspopt {

class LinearizedForm;    // core/opt/linearized_form.h
class ScalarisedSolves;  // core/opt/scalarised_solves.h

// Whether a problem may be evaluated from several threads at once (pagmo's thread_safety).
enum class ThreadSafety {
  kNone,      // one thread at a time: its evaluations change state the next one reads
  kConstant,  // evaluations are const and share nothing mutable (or lock it): any number at once
};

// The objective value a multi-objective problem gives a point outside its domain (a design that
// does not assemble): finite, so that crowding distances and hypervolumes stay numbers, and larger
// than any value inside the domain, so that every such point dominates it.
inline constexpr double kInfeasibleObjective = 1e12;

// A nonlinear optimisation problem: minimise f(x) subject to
//   lower_bounds ≤ x ≤ upper_bounds  and  constraint_lower ≤ c(x) ≤ constraint_upper.
//
// Required: name(), parameter_count(), start() and the objective, given either as residuals (least
// squares: f = ½‖r(x)‖², residual_count() > 0, override Residuals), as a scalar (override
// Objective) or as a vector (objective_count() > 1, override Objectives: a multi-objective problem,
// for ParetoSearch). Everything else is optional with the defaults below: no exact derivatives, no
// bounds, no constraints, no capabilities. A problem that overrides none of the objectives fails
// its first evaluation with a message saying so (the solve's record carries it); AutoDiffProblem
// (core/opt/autodiff_problem.h) checks the same at compile time.
//
// Arrays are plain, contiguous and caller-owned: x has parameter_count() entries; Jacobians are
// row-major (one row per residual or constraint). An evaluation that returns true fills every
// entry it was asked for; each solve checks that it did (CountingProblem). A problem is immutable;
// thread_safety() says whether it may be evaluated from several threads at once (the default:
// yes), and code that runs evaluations on threads asks it. Solvers count evaluations; problems do
// not.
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
  // problem's domain; the solver then rejects the step. Default: throws std::logic_error (the
  // problem overrides no objective).
  virtual bool Residuals(const double* x, double* residuals, double* jacobian) const;

  // Sparse least squares (pagmo's gradient_sparsity): the structure of ∂r/∂x, fixed for the
  // problem, or nullptr (a dense Jacobian). A problem that states it fills SparseResiduals: r(x)
  // and, when `jacobian_values` is not null, the pattern's nonzeros() values in its order. Solvers
  // that use it (ceres) call SparseResiduals instead of Residuals with a Jacobian; the others ask
  // Residuals for the dense one, which a problem may decline beyond its size (the solve refuses
  // dense derivatives past limits::kMaxDenseDerivativeDoubles before evaluating anything).
  // Default SparseResiduals: throws std::logic_error.
  virtual const SparsityPattern* residual_sparsity() const { return nullptr; }
  virtual bool SparseResiduals(const double* x, double* residuals, double* jacobian_values) const;

  // f(x) and, when `gradient` is not null, ∇f(x). Default: ½‖r(x)‖² and Jᵀr from Residuals (from
  // SparseResiduals where the problem states a residual_sparsity()).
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
  // Sparse second derivatives, with has_hessian(): the structure of the Lagrangian Hessian's lower
  // triangle (every entry row ≥ column, sorted by row, then column), fixed for the problem, or
  // nullptr (dense: LagrangianHessian). A problem that states it fills SparseLagrangianHessian
  // with the pattern's nonzeros() values of the same matrix; solvers that use it (ipopt) call it
  // instead of LagrangianHessian, which such a problem may decline beyond its size (the solve
  // refuses n² doubles past limits::kMaxDenseDerivativeDoubles for the other solvers). Default
  // SparseLagrangianHessian: throws std::logic_error.
  virtual const SparsityPattern* hessian_sparsity() const { return nullptr; }
  virtual bool SparseLagrangianHessian(const double* x, double objective_factor,
                                       const double* multipliers, double* values) const;

  // Multi-objective problems (pagmo's get_nobj): objective_count() values at x into `values`;
  // false outside the domain. Default: one objective, Objective's value.
  virtual int objective_count() const { return 1; }
  virtual bool Objectives(const double* x, double* values) const;

  // Capabilities a solver may use, or nullptr: the problem's own linear least-squares form (the
  // paper's linearized least squares solves in one step what offers it), and a multi-objective
  // problem's solves of its scalarisations (ParetoSearch's gradient-based polish).
  virtual const LinearizedForm* linearized_form() const { return nullptr; }
  virtual const ScalarisedSolves* scalarised_solves() const { return nullptr; }

  virtual ThreadSafety thread_safety() const { return ThreadSafety::kConstant; }

  // Derived facts, for solvers deciding whether they apply.
  bool is_least_squares() const { return residual_count() > 0; }
  bool has_bounds() const;
  bool has_constraints() const { return constraint_count() > 0; }
};

// Largest violation of the bounds and constraints at x (0 when feasible).
double ConstraintViolation(const Problem& problem, const Eigen::VectorXd& x);

}  // namespace suspopt
