#include "core/kinematics/t_bar.h"

#include <ceres/jet.h>

#include <algorithm>
#include <cmath>

namespace suspopt {
namespace {

using PoseJet = ceres::Jet<double, 2>;  // along (θ, φ)

// The residuals |end − drop|² − length² (mm²) and their Jacobian in (θ, φ).
void Residuals(const TBarInfo& bar, const std::array<Vec3, 2>& drops, const TBarPose& pose,
               Eigen::Vector2d& f, Eigen::Matrix2d& jacobian) {
  const auto ends = TBarEnds<PoseJet>(bar, PoseJet(pose.heave_rad, 0), PoseJet(pose.twist_rad, 1));
  for (Eigen::Index i = 0; i < 2; ++i) {
    const auto k = static_cast<std::size_t>(i);
    const PoseJet r = (ends[k] - drops[k].cast<PoseJet>()).squaredNorm() -
                      PoseJet(bar.drop_length[k] * bar.drop_length[k]);
    f(i) = r.a;
    jacobian.row(i) = r.v.transpose();
  }
}

}  // namespace

Eigen::Matrix2d TBarJacobian(const TBarInfo& bar, const std::array<Vec3, 2>& drops,
                             const TBarPose& pose) {
  Eigen::Vector2d f;
  Eigen::Matrix2d jacobian;
  Residuals(bar, drops, pose, f, jacobian);
  return jacobian;
}

std::optional<TBarPose> SolveTBar(const TBarInfo& bar, const std::array<Vec3, 2>& drops,
                                  const TBarPose& guess) {
  // Squared lengths to 1e-12 relative: each drop link's length to about 1e-10 mm.
  const double tolerance = 1e-12 * std::max(bar.drop_length[0] * bar.drop_length[0],
                                            bar.drop_length[1] * bar.drop_length[1]);
  TBarPose pose = guess;
  Eigen::Vector2d f;
  Eigen::Matrix2d jacobian;
  for (int iteration = 0; iteration < 50; ++iteration) {
    Residuals(bar, drops, pose, f, jacobian);
    if (!f.allFinite()) return std::nullopt;
    if (f.cwiseAbs().maxCoeff() <= tolerance) return pose;
    // A dead point: the drop links in line with the T's motion, the two rows dependent.
    const double scale = jacobian.row(0).norm() * jacobian.row(1).norm();
    if (!(std::abs(jacobian.determinant()) > 1e-12 * scale)) return std::nullopt;
    const Eigen::Vector2d step = jacobian.partialPivLu().solve(f);
    pose.heave_rad -= step(0);
    pose.twist_rad -= step(1);
  }
  return std::nullopt;
}

}  // namespace suspopt
