// A T-bar anti-roll bar (docs/axles.md): a rigid T whose stem pivots on the chassis at `pivot`
// and whose crossbar's two ends are joined to the corners by drop links (usually to the rockers).
// Its crossbar's midpoint stays in the car's centre plane, so the T has two degrees of freedom:
// its heave angle θ, a turn about the lateral axis through the pivot (the stem tilting fore and
// aft, as both wheels rise), and its twist φ, a turn about its own stem (as the body rolls, the
// bar's torsion). Both drop links' lengths fix them. It constrains neither corner: it is solved
// after them, position by position.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <Eigen/LU>
#include <array>
#include <cmath>
#include <optional>
#include <string>

#include "core/kinematics/body_point.h"
#include "core/kinematics/geometry.h"

namespace suspopt {

// The T at design, as the axle resolves it.
struct TBarInfo {
  std::string name;
  Vec3 pivot = Vec3::Zero();                             // on the chassis, mm
  std::array<Vec3, 2> ends{Vec3::Zero(), Vec3::Zero()};  // the crossbar's left and right ends
  std::array<BodyPoint, 2> drops{};                      // each drop link's end on its corner
  std::array<double, 2> drop_length{0.0, 0.0};           // mm
  Vec3 lateral = Vec3::UnitY();                          // the axis of θ: the frame's Left()
  Vec3 stem = Vec3::UnitZ();                  // the axis of φ at design: pivot → midpoint
  std::optional<double> rate = std::nullopt;  // N·m per degree of twist
};

// The T's pose: θ and φ in radians from design.
struct TBarPose {
  double heave_rad = 0.0;
  double twist_rad = 0.0;
};

// The crossbar's ends at pose (θ, φ): turned by φ about the design stem, then by θ about the
// lateral axis, both through the pivot.
template <typename T>
std::array<Vec3Of<T>, 2> TBarEnds(const TBarInfo& bar, const T& heave, const T& twist) {
  std::array<Vec3Of<T>, 2> ends;
  for (std::size_t i = 0; i < 2; ++i) {
    const Vec3Of<T> arm = (bar.ends[i] - bar.pivot).cast<T>();
    ends[i] = bar.pivot.cast<T>() + Eigen::AngleAxis<T>(heave, bar.lateral.cast<T>()) *
                                        (Eigen::AngleAxis<T>(twist, bar.stem.cast<T>()) * arm);
  }
  return ends;
}

// The Jacobian of the two drop links' squared-length residuals |end − drop|² − length² with
// respect to (θ, φ) at `pose`, rows left and right.
Eigen::Matrix2d TBarJacobian(const TBarInfo& bar, const std::array<Vec3, 2>& drops,
                             const TBarPose& pose);

// The pose at which both drop links, from the corners' points `drops` (left, right), have their
// lengths: Newton from `guess` on the two length equations (residuals below 1e-10 mm²); nullopt
// when it does not converge in 50 steps or the Jacobian is singular (the drop links in line with
// the crossbar: a dead point).
std::optional<TBarPose> SolveTBar(const TBarInfo& bar, const std::array<Vec3, 2>& drops,
                                  const TBarPose& guess);

// θ and φ as Jets along whatever the drop points' Jets carry (the wheel travels): the solved
// `pose` refined by one Newton step in Jets, so the derivatives are the implicit function's,
// exact. `pose` must solve `drops`' values (SolveTBar).
template <typename Jet>
std::array<Jet, 2> TBarPoseJets(const TBarInfo& bar, const std::array<Vec3Of<Jet>, 2>& drops,
                                const TBarPose& pose) {
  const std::array<Vec3, 2> ends = TBarEnds<double>(bar, pose.heave_rad, pose.twist_rad);
  std::array<Vec3, 2> at;
  Eigen::Matrix<Jet, 2, 1> f;
  for (std::size_t i = 0; i < 2; ++i) {
    at[i] = Vec3(drops[i].x().a, drops[i].y().a, drops[i].z().a);
    f(static_cast<Eigen::Index>(i)) = (ends[i].cast<Jet>() - drops[i]).squaredNorm() -
                                      Jet(bar.drop_length[i] * bar.drop_length[i]);
  }
  const Eigen::Matrix2d inverse = TBarJacobian(bar, at, pose).inverse();
  const Eigen::Matrix<Jet, 2, 1> step = inverse.cast<Jet>() * f;
  return {Jet(pose.heave_rad) - step(0), Jet(pose.twist_rad) - step(1)};
}

}  // namespace suspopt
