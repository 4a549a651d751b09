#include "core/kinematics/position_constraint.h"

#include <string>
#include <unsupported/Eigen/AutoDiff>

#include "core/common/error.h"
#include "core/kinematics/carrier_frame.h"

namespace suspopt {
namespace {

// A strut axis' unit normal at design as a function of its top mount T, and its derivative with
// respect to T (normal 0: n1 = unit(u × e_k), e_k the coordinate axis least aligned with
// u = unit(T − P); normal 1: n2 = u × n1).
Eigen::Matrix3d StrutNormalDerivative(const Vec3& top, const Vec3& point, int normal) {
  using Scalar = Eigen::AutoDiffScalar<Eigen::Vector3d>;
  using V = Eigen::Matrix<Scalar, 3, 1>;
  V t;
  for (int k = 0; k < 3; ++k) t(k) = Scalar(top(k), 3, k);
  const V d = t - point.cast<Scalar>();
  Eigen::Index least = 0;
  (top - point).cwiseAbs().minCoeff(&least);
  const V u = d / sqrt(d.squaredNorm());
  const V c = u.cross(Vec3::Unit(least).cast<Scalar>());
  const V n1 = c / sqrt(c.squaredNorm());
  const V n = normal == 0 ? n1 : V(u.cross(n1));
  Eigen::Matrix3d derivative;
  for (int k = 0; k < 3; ++k) derivative.row(k) = n(k).derivatives().transpose();
  return derivative;
}

}  // namespace

Vec3 DistanceConstraint::JointDerivative(const JointContext& at) const {
  const Vec3 d = at.point - at.chassis;
  const double l = length;
  return -d / l +
         (d.squaredNorm() + l * l) / (2.0 * l * l) * (at.design_point - at.design_chassis) / l;
}

Vec3 PointOnLineConstraint::JointDerivative(const JointContext& at) const {
  // F = n · (T − M) with n = R n₀(T): R maps design directions to the pose (through the triad
  // coordinates).
  const CarrierPose& pose = *at.pose;
  const Vec3 n = PointFromTriad(pose, normal_triad) - pose.gs;
  const Eigen::Matrix3d d_n0 = StrutNormalDerivative(at.design_chassis, at.design_point, normal);
  Eigen::Matrix3d d_n;
  for (int k = 0; k < 3; ++k) {
    const Vec3 triad = TriadCoordinates(*at.design_pose, at.design_pose->gs + d_n0.col(k));
    d_n.col(k) = PointFromTriad(pose, triad) - pose.gs;
  }
  return n + d_n.transpose() * (at.chassis - at.point);
}

void DistanceConstraint::Place(const ConstraintPlacement& at) {
  length = (at.point - at.chassis).norm();
  if (length < kCoincidentMm) {
    throw InputError("link '" + std::string(at.link) + "' has zero length: carrier point '" +
                         std::string(at.carrier_point) + "' coincides with chassis joint '" +
                         std::string(at.joint) + "'",
                     "links." + std::string(at.link));
  }
}

void PointOnLineConstraint::Place(const ConstraintPlacement& at) {
  // The axis through the carrier point and the top mount at design, fixed in the carrier: its
  // two unit normals, n1 ⊥ the coordinate axis least aligned with it, n2 = u × n1.
  if ((at.chassis - at.point).norm() < kCoincidentMm) {
    throw InputError("strut '" + std::string(at.link) + "' has no axis: its top mount '" +
                         std::string(at.joint) + "' coincides with carrier point '" +
                         std::string(at.carrier_point) + "'",
                     "links." + std::string(at.link));
  }
  const Vec3 u = (at.chassis - at.point).normalized();
  Eigen::Index least = 0;
  u.cwiseAbs().minCoeff(&least);
  const Vec3 n1 = u.cross(Vec3::Unit(least)).normalized();
  const Vec3 n = normal == 0 ? n1 : Vec3(u.cross(n1));
  normal_triad = TriadCoordinates(at.design_pose, at.design_pose.gs + n);
}

double PositionConstraint::ResidualAt(const CarrierPose& pose, const DriverValues& inputs) const {
  const PoseTriad pose_triad(pose);
  const Vec3 m = pose_triad.Point(triad);
  const Vec3 at = ChassisAt(inputs);
  return std::visit([&](const auto& k) { return k.Residual(pose_triad, triad, m, at, nullptr); },
                    kind);
}

}  // namespace suspopt
