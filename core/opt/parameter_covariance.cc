#include "core/opt/parameter_covariance.h"

#include <cmath>
#include <limits>

#include "core/common/internal/dense_decompositions.h"

namespace suspopt {

std::optional<ParameterCovariance> LeastSquaresCovariance(const Problem& problem,
                                                          const Eigen::VectorXd& x) {
  const int n = problem.parameter_count();
  const int m = problem.residual_count();
  if (m <= n || n <= 0 || !problem.has_derivatives() || x.size() != n) return std::nullopt;
  Eigen::VectorXd r(m);
  // Row-major, as the Problem interface lays out its Jacobian.
  Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> j(m, n);
  if (!problem.Residuals(x.data(), r.data(), j.data()) || !r.allFinite() || !j.allFinite()) {
    return std::nullopt;
  }
  const SingularValueDecomposition svd = JacobiSvd(j, Eigen::ComputeThinU | Eigen::ComputeThinV);
  ParameterCovariance result;
  result.singular_values = svd.singular_values;
  result.degrees_of_freedom = m - n;
  result.residual_variance = r.squaredNorm() / result.degrees_of_freedom;
  const double largest = svd.singular_values(0);
  const double threshold = 1e-10 * largest;
  Eigen::VectorXd inverse_squares = Eigen::VectorXd::Zero(n);
  for (int k = 0; k < n; ++k) {
    if (largest > 0.0 && svd.singular_values(k) > threshold) {
      inverse_squares(k) = 1.0 / (svd.singular_values(k) * svd.singular_values(k));
      ++result.rank;
    }
  }
  result.covariance =
      result.residual_variance * svd.v * inverse_squares.asDiagonal() * svd.v.transpose();
  result.standard_errors = result.covariance.diagonal().cwiseMax(0.0).cwiseSqrt();
  // A parameter that moves along an undetermined direction is not fixed by the data, however
  // small its share of that direction; 1e-8 keeps rounding in V from marking every parameter.
  for (int k = result.rank; k < n; ++k) {
    for (int i = 0; i < n; ++i) {
      if (std::abs(svd.v(i, k)) > 1e-8) {
        result.standard_errors(i) = std::numeric_limits<double>::infinity();
      }
    }
  }
  result.condition_number = result.rank == n ? largest / svd.singular_values(n - 1)
                                             : std::numeric_limits<double>::infinity();
  result.weakest_direction = svd.v.col(n - 1);
  Eigen::Index top = 0;
  result.weakest_direction.cwiseAbs().maxCoeff(&top);
  if (result.weakest_direction(top) < 0.0) result.weakest_direction = -result.weakest_direction;
  return result;
}

}  // namespace suspopt
