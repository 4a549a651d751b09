#include "problems/rms_bounded_problem.h"

#include <cmath>
#include <limits>
#include <utility>

#include "core/common/error.h"

namespace suspopt {

RmsBoundedProblem::RmsBoundedProblem(WholeMechanismProblem objective, WholeMechanismProblem bounded,
                                     double max_rms)
    : objective_(std::move(objective)), bounded_(std::move(bounded)), max_rms_(max_rms) {
  if (bounded_.targets().size() != 1) {
    throw InputError("an RMS-bounded problem bounds exactly one target");
  }
  if (!(max_rms >= 0.0) || !std::isfinite(max_rms)) {
    throw InputError("an RMS bound must be a finite number of 0 or more");
  }
  if (objective_.parameter_count() != bounded_.parameter_count() ||
      objective_.start() != bounded_.start() ||
      objective_.lower_bounds() != bounded_.lower_bounds()) {
    throw InputError("an RMS-bounded problem needs two problems with the same parameters");
  }
}

Eigen::VectorXd RmsBoundedProblem::constraint_lower() const {
  return Eigen::VectorXd::Constant(1, -std::numeric_limits<double>::infinity());
}

Eigen::VectorXd RmsBoundedProblem::constraint_upper() const {
  return Eigen::VectorXd::Constant(1, max_rms_ * max_rms_);
}

bool RmsBoundedProblem::Constraints(const double* x, double* values, double* jacobian) const {
  const int m = bounded_.residual_count();
  const int n = bounded_.parameter_count();
  Eigen::VectorXd r(m);
  Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> j;
  if (jacobian != nullptr) j.resize(m, n);
  if (!bounded_.Residuals(x, r.data(), jacobian != nullptr ? j.data() : nullptr)) return false;
  // The target's weight scales its residuals; the bound is on the unweighted RMS.
  const double weight = bounded_.targets()[0].weight;
  const double scale = 1.0 / (weight * weight * static_cast<double>(m));
  values[0] = scale * r.squaredNorm();
  if (jacobian != nullptr) {
    Eigen::Map<Eigen::RowVectorXd>(jacobian, n) = 2.0 * scale * (r.transpose() * j);
  }
  return std::isfinite(values[0]);
}

}  // namespace suspopt
