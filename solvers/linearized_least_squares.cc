#include "solvers/linearized_least_squares.h"

#include <cstdio>
#include <nlohmann/json.hpp>

#include "core/common/internal/dense_decompositions.h"
#include "core/opt/linearized_form.h"

namespace suspopt {

std::string LinearizedLeastSquares::Unsupported(const Problem& problem) const {
  if (problem.linearized_form() != nullptr) return {};
  return "the linearized least squares (paper, eq. 9-22) solves problems with a linear "
         "least-squares form (the chassis-joint fits); '" +
         problem.name() + "' has none";
}

nlohmann::json LinearizedLeastSquares::options() const {
  return {{"method", "paper eq. 9-22, minimum-norm SVD correction from the base joint"}};
}

namespace {

// A linear solve's outcome: the parameters and how they were found.
struct LinearSolution {
  Eigen::VectorXd parameters;
  std::string message;
};

LinearSolution SolveLinearSystem(const LinearizedForm& form) {
  const LinearSystem system = form.Linearized();
  const Eigen::MatrixXd reduced = system.matrix * system.basis;  // δ = Q η
  const SingularValueDecomposition svd =
      JacobiSvd(reduced, Eigen::ComputeThinU | Eigen::ComputeThinV);
  // Eq. 13–16 in the SVD basis: η = Σ_i (u_iᵀ d / σ_i) v_i, minimum norm.
  const Eigen::VectorXd beta = svd.u.transpose() * system.rhs;
  const Eigen::VectorXd& sigma = svd.singular_values;
  const double rank_floor = system.rcond * (sigma.size() ? sigma(0) : 0.0);
  const auto step = [&](double lambda) {  // damped: σ / (σ² + λ²) instead of 1 / σ
    Eigen::VectorXd eta = Eigen::VectorXd::Zero(sigma.size());
    for (Eigen::Index i = 0; i < sigma.size(); ++i) {
      if (sigma(i) > rank_floor)
        eta(i) = beta(i) * sigma(i) / (sigma(i) * sigma(i) + lambda * lambda);
    }
    return Eigen::VectorXd(system.basis * (svd.v * eta));
  };
  Eigen::VectorXd delta = step(0.0);
  // Guarded: the least-squares step with |δ| ≤ max_step, i.e. the smallest damping λ whose step
  // fits the ball (|δ| is decreasing in λ; bisection on λ).
  bool limited = false;
  if (delta.norm() > system.max_step) {
    limited = true;
    double lo = 0.0, hi = sigma.size() ? sigma(0) : 1.0;
    while (step(hi).norm() > system.max_step) hi *= 2.0;
    for (int k = 0; k < 200 && hi - lo > 1e-14 * hi; ++k) {
      const double mid = 0.5 * (lo + hi);
      (step(mid).norm() > system.max_step ? lo : hi) = mid;
    }
    delta = step(hi);
  }
  char message[300];
  std::snprintf(message, sizeof message, "%s in %d free direction(s), singular values %.3g..%.3g%s",
                system.description.c_str(), static_cast<int>(system.basis.cols()),
                sigma.size() ? sigma(0) : 0.0, sigma.size() ? sigma(sigma.size() - 1) : 0.0,
                limited ? "; correction limited to max_move (ill-conditioned fit)" : "");
  return {form.ParametersForStep(delta), message};
}

}  // namespace

void LinearizedLeastSquares::Minimize(const CountingProblem& problem, const SolveLimits&,
                                      SolverSummary* summary) const {
  LinearSolution solution = SolveLinearSystem(*problem.linearized_form());
  summary->parameters = std::move(solution.parameters);
  summary->iterations = 1;
  if (!summary->parameters.allFinite()) {
    summary->status = SolverStatus::kNumericalFailure;
    summary->message = "the linear system gave a non-finite joint";
  } else {
    summary->status = SolverStatus::kConverged;
    summary->message = std::move(solution.message);
  }
}

void RegisterLinearizedLeastSquares(SolverRegistry& registry) {
  registry.Add({.name = "lls",
                .help = "the paper's linearized least squares (eq. 9-22): problems with a linear "
                        "form (joint fits)",
                .uses = {SolverUse::kGeneral},
                .make = [](const SolverSettings&, SolverUse) {
                  return std::make_unique<LinearizedLeastSquares>();
                }});
}

}  // namespace suspopt
