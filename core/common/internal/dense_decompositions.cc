#include "core/common/internal/dense_decompositions.h"

#include <Eigen/QR>
#include <Eigen/SVD>

namespace suspopt {

SingularValueDecomposition JacobiSvd(const Eigen::Ref<const Eigen::MatrixXd>& a, unsigned options) {
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(a, options);
  return {.singular_values = svd.singularValues(),
          .u = svd.computeU() ? Eigen::MatrixXd(svd.matrixU()) : Eigen::MatrixXd(),
          .v = svd.computeV() ? Eigen::MatrixXd(svd.matrixV()) : Eigen::MatrixXd()};
}

Eigen::VectorXd MinimumNormLeastSquares(const Eigen::Ref<const Eigen::MatrixXd>& a,
                                        const Eigen::Ref<const Eigen::VectorXd>& b) {
  return a.completeOrthogonalDecomposition().solve(b);
}

}  // namespace suspopt
