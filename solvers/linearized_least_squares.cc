#include "solvers/linearized_least_squares.h"

#include <Eigen/SVD>
#include <cstdio>
#include <nlohmann/json.hpp>

#include "problems/joint_fit_problem.h"
#include "problems/line_fit_problem.h"

namespace suspopt {

std::string LinearizedLeastSquares::Unsupported(const Problem& problem) const {
  if (dynamic_cast<const JointFitProblem*>(&problem) != nullptr) return {};
  if (dynamic_cast<const LineFitProblem*>(&problem) != nullptr) return {};
  return "the linearized least squares (paper, eq. 9-22) solves chassis-joint fits only; '" +
         problem.name() + "' is not one";
}

nlohmann::json LinearizedLeastSquares::options() const {
  return {{"method", "paper eq. 9-22, minimum-norm SVD correction from the base joint"}};
}

namespace {

// A linear solve's outcome: the parameters and, when they are usable, how they were found.
struct LinearSolution {
  Eigen::VectorXd parameters;
  std::string message;
};

// A strut's top mount: the residuals are linear, A x − b, so one least-squares solve.
LinearSolution SolveLineFit(const LineFitProblem& line) {
  return {line.rows().jacobiSvd(Eigen::ComputeThinU | Eigen::ComputeThinV).solve(line.rhs()),
          "linear least squares for the point closest to the strut axis lines"};
}

LinearSolution SolveSphereFit(const JointFitProblem& fit) {
  Eigen::MatrixX3d rows;  // a_k, b_k, c_k
  Eigen::VectorXd rhs;    // L_k
  LinearizedSphereSystem(fit.spec().trajectories, &rows, &rhs);
  const Vec3 base = -2.0 * fit.spec().base_joint;           // X', Y', Z'
  const Eigen::VectorXd d = rhs - rows * base;              // eq. 12
  const Eigen::MatrixXd reduced = rows * fit.free_basis();  // δ = Q η
  Eigen::JacobiSVD<Eigen::MatrixXd> svd(reduced, Eigen::ComputeThinU | Eigen::ComputeThinV);
  // Eq. 13–16 in the SVD basis: η = Σ_i (u_iᵀ d / σ_i) v_i, minimum norm. The joint moves by |δ|/2.
  const Eigen::VectorXd beta = svd.matrixU().transpose() * d;
  const Eigen::VectorXd& sigma = svd.singularValues();
  const double rank_floor = fit.spec().rcond * (sigma.size() ? sigma(0) : 0.0);
  const auto correction = [&](double lambda) {  // damped: σ / (σ² + λ²) instead of 1 / σ
    Eigen::VectorXd eta = Eigen::VectorXd::Zero(sigma.size());
    for (Eigen::Index i = 0; i < sigma.size(); ++i) {
      if (sigma(i) > rank_floor)
        eta(i) = beta(i) * sigma(i) / (sigma(i) * sigma(i) + lambda * lambda);
    }
    return Vec3(fit.free_basis() * (svd.matrixV() * eta));
  };
  Vec3 delta = correction(0.0);
  // Guarded: the least-squares correction with |c − c0| ≤ max_move, i.e. the smallest damping λ
  // whose correction fits the ball (|δ| is decreasing in λ; bisection on log λ).
  const double limit = 2.0 * fit.max_move_mm();  // δ = −2 (c − c0)
  bool limited = false;
  if (delta.norm() > limit) {
    limited = true;
    double lo = 0.0, hi = sigma.size() ? sigma(0) : 1.0;
    while (correction(hi).norm() > limit) hi *= 2.0;
    for (int k = 0; k < 200 && hi - lo > 1e-14 * hi; ++k) {
      const double mid = 0.5 * (lo + hi);
      (correction(mid).norm() > limit ? lo : hi) = mid;
    }
    delta = correction(hi);
  }
  const Vec3 joint = -0.5 * (base + delta);  // eq. 17–18
  char message[200];
  std::snprintf(message, sizeof message,
                "linear solve in %d free direction(s), singular values %.3g..%.3g%s",
                fit.free_dimensions(), sigma.size() ? sigma(0) : 0.0,
                sigma.size() ? sigma(sigma.size() - 1) : 0.0,
                limited ? "; correction limited to max_move (ill-conditioned fit)" : "");
  return {fit.ParametersFor(joint), message};
}

}  // namespace

void LinearizedLeastSquares::Minimize(const CountingProblem& problem, const SolveLimits&,
                                      SolverSummary* summary) const {
  const auto* line = dynamic_cast<const LineFitProblem*>(&problem.inner());
  LinearSolution solution =
      line != nullptr ? SolveLineFit(*line)
                      : SolveSphereFit(dynamic_cast<const JointFitProblem&>(problem.inner()));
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
                .help = "the paper's linearized least squares (eq. 9-22): chassis-joint fits only",
                .uses = {SolverUse::kGeneral},
                .make = [](const SolverSettings&, SolverUse) {
                  return std::make_unique<LinearizedLeastSquares>();
                }});
}

}  // namespace suspopt
