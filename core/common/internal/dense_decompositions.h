#ifndef SUSPOPT_CORE_COMMON_DENSE_DECOMPOSITIONS_H_
#define SUSPOPT_CORE_COMMON_DENSE_DECOMPOSITIONS_H_

// The dense decompositions suspopt's fits use, compiled in one translation unit: each
// instantiation of Eigen's JacobiSVD (with its QR preconditioners) or complete orthogonal
// decomposition costs 10–50 s of compile time, once per matrix type and translation unit.

#include <Eigen/Core>

namespace suspopt {

// A singular value decomposition A = U Σ Vᵀ.
struct SingularValueDecomposition {
  Eigen::VectorXd singular_values;  // descending, min(rows, cols) of them
  Eigen::MatrixXd u;                // as asked for by the options, else empty
  Eigen::MatrixXd v;
};

// Eigen's two-sided Jacobi SVD of `a` (accurate to the working precision for any shape).
// `options` are Eigen's: 0 for the singular values only, or Eigen::ComputeThinU / ComputeFullU
// combined with ComputeThinV / ComputeFullV. Never throws; a NaN in `a` gives NaN values.
SingularValueDecomposition JacobiSvd(const Eigen::Ref<const Eigen::MatrixXd>& a,
                                     unsigned options = 0);

// The minimum-norm least-squares solution of a x = b (complete orthogonal decomposition, rank
// decided by Eigen's default threshold). b.size() must equal a.rows().
Eigen::VectorXd MinimumNormLeastSquares(const Eigen::Ref<const Eigen::MatrixXd>& a,
                                        const Eigen::Ref<const Eigen::VectorXd>& b);

}  // namespace suspopt

#endif  // SUSPOPT_CORE_COMMON_DENSE_DECOMPOSITIONS_H_
