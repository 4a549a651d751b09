#include "core/opt/first_order_error.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "core/common/internal/dense_decompositions.h"

namespace suspopt {
namespace {

constexpr double kActive = 1e-6;

bool AtLower(double value, double bound) {
  return std::isfinite(bound) && value - bound <= kActive * std::max(1.0, std::abs(bound));
}
bool AtUpper(double value, double bound) {
  return std::isfinite(bound) && bound - value <= kActive * std::max(1.0, std::abs(bound));
}

// min ‖b − A λ‖ over λ with λ_j ≥ 0 where `signed_`[j] (the others free): Lawson–Hanson's
// active-set method, the free columns always in the passive set. Returns the residual b − A λ.
Eigen::VectorXd BoundedLeastSquaresResidual(const Eigen::MatrixXd& a, const Eigen::VectorXd& b,
                                            const std::vector<bool>& signed_) {
  const Eigen::Index k = a.cols();
  std::vector<bool> passive(static_cast<std::size_t>(k));
  for (Eigen::Index j = 0; j < k; ++j) passive[j] = !signed_[j];
  // The least-squares solution on the passive columns (zero elsewhere).
  const auto solve = [&]() {
    std::vector<Eigen::Index> columns;
    for (Eigen::Index j = 0; j < k; ++j) {
      if (passive[j]) columns.push_back(j);
    }
    Eigen::VectorXd s = Eigen::VectorXd::Zero(k);
    if (columns.empty()) return s;
    Eigen::MatrixXd sub(a.rows(), static_cast<Eigen::Index>(columns.size()));
    for (std::size_t c = 0; c < columns.size(); ++c) sub.col(c) = a.col(columns[c]);
    const Eigen::VectorXd z = MinimumNormLeastSquares(sub, b);
    for (std::size_t c = 0; c < columns.size(); ++c) s(columns[c]) = z(c);
    return s;
  };
  Eigen::VectorXd lambda = solve();  // the free columns' fit: the method's feasible start
  const double tolerance =
      1e-12 * std::max(1.0, b.cwiseAbs().maxCoeff()) * std::max(1.0, a.cwiseAbs().maxCoeff());
  // Each outer step moves one column in; the method terminates in finitely many steps, and 3k
  // bounds them against rounding.
  for (Eigen::Index step = 0; step < 3 * k + 3; ++step) {
    const Eigen::VectorXd w = a.transpose() * (b - a * lambda);
    Eigen::Index best = -1;
    for (Eigen::Index j = 0; j < k; ++j) {
      if (!passive[j] && w(j) > tolerance && (best < 0 || w(j) > w(best))) best = j;
    }
    if (best < 0) break;
    passive[best] = true;
    for (Eigen::Index inner = 0; inner <= k; ++inner) {
      const Eigen::VectorXd s = solve();
      double alpha = 1.0;
      for (Eigen::Index j = 0; j < k; ++j) {
        if (passive[j] && signed_[j] && s(j) <= 0.0) {
          alpha = std::min(alpha, lambda(j) / (lambda(j) - s(j)));
        }
      }
      lambda += alpha * (s - lambda);
      if (alpha == 1.0) break;
      for (Eigen::Index j = 0; j < k; ++j) {
        if (passive[j] && signed_[j] && lambda(j) <= tolerance) {
          passive[j] = false;
          lambda(j) = 0.0;
        }
      }
    }
  }
  return b - a * lambda;
}

}  // namespace

double FirstOrderError(const Problem& problem, const Eigen::VectorXd& x) {
  constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  if (!problem.has_derivatives()) return kNaN;
  try {
    const int n = problem.parameter_count();
    Eigen::VectorXd g(n);
    double value = kNaN;
    if (!problem.Objective(x.data(), &value, g.data()) || !g.allFinite()) return kNaN;
    const int m = problem.constraint_count();
    const Eigen::VectorXd lower = problem.lower_bounds(), upper = problem.upper_bounds();
    if (m == 0) {
      // Bounds alone: each active bound's multiplier takes its component of the gradient where
      // the sign allows, so the error is the projected gradient's, in O(n) (the general path
      // below would hold n doubles per active bound: 10⁹ for the obstacle of a 10⁵-unknown
      // minimal surface).
      double largest = 0.0;
      for (int i = 0; i < n; ++i) {
        const bool at_lower = AtLower(x(i), lower(i)), at_upper = AtUpper(x(i), upper(i));
        const double error = at_lower && at_upper ? 0.0
                             : at_lower           ? std::max(0.0, -g(i))
                             : at_upper           ? std::max(0.0, g(i))
                                                  : std::abs(g(i));
        largest = std::max(largest, error);
      }
      return largest;
    }
    // The active constraints' and bounds' normals, each as the direction its multiplier pushes.
    std::vector<Eigen::VectorXd> normals;
    std::vector<bool> signed_;
    {
      Eigen::VectorXd c(m);
      Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> jacobian(m, n);
      if (!problem.Constraints(x.data(), c.data(), jacobian.data()) || !jacobian.allFinite() ||
          !c.allFinite()) {
        return kNaN;
      }
      const Eigen::VectorXd lower = problem.constraint_lower(), upper = problem.constraint_upper();
      for (int i = 0; i < m; ++i) {
        const Eigen::VectorXd normal = jacobian.row(i).transpose();
        if (lower(i) == upper(i)) {
          normals.push_back(normal);
          signed_.push_back(false);
        } else if (AtLower(c(i), lower(i))) {
          normals.push_back(normal);
          signed_.push_back(true);
        } else if (AtUpper(c(i), upper(i))) {
          normals.push_back(-normal);
          signed_.push_back(true);
        }
      }
    }
    for (int i = 0; i < n; ++i) {
      const bool at_lower = AtLower(x(i), lower(i)), at_upper = AtUpper(x(i), upper(i));
      if (!at_lower && !at_upper) continue;
      normals.push_back(Eigen::VectorXd::Unit(n, i) * (at_lower ? 1.0 : -1.0));
      signed_.push_back(!(at_lower && at_upper));  // a fixed variable's multiplier is free
    }
    if (normals.empty()) return g.cwiseAbs().maxCoeff();
    Eigen::MatrixXd a(n, static_cast<Eigen::Index>(normals.size()));
    for (std::size_t j = 0; j < normals.size(); ++j) a.col(j) = normals[j];
    return BoundedLeastSquaresResidual(a, g, signed_).cwiseAbs().maxCoeff();
  } catch (...) {
    return kNaN;
  }
}

}  // namespace suspopt
