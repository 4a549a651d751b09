#include "core/kinematics/position_constraint.h"

#include <unsupported/Eigen/AutoDiff>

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

double DistanceConstraint::Residual(const PoseTriad& triad, const Vec3& t, const Vec3& m,
                                    const Vec3& chassis, PoseRow* row) const {
  const Vec3 diff = m - chassis;
  if (row != nullptr) {
    // With w = (M − C)/l and M = G_s + α e1 + β e2 + γ e1 × e2:
    //   ∂F/∂G = β w + γ (w × e1),  ∂F/∂G_d = α w − γ (w × e2),  ∂F/∂G_s = w − ∂F/∂G − ∂F/∂G_d.
    const Vec3 w = diff / length;
    row->g = t.y() * w + t.z() * w.cross(triad.e1);
    row->gd = t.x() * w - t.z() * w.cross(triad.e2);
    row->gs = w - row->g - row->gd;
  }
  return (diff.squaredNorm() - length * length) / (2.0 * length);
}

double DistanceConstraint::RackTerm(const PoseTriad&, const Vec3& m, const Vec3& chassis,
                                    const Vec3& rack) const {
  return -(m - chassis).dot(rack) / length;
}

double DistanceConstraint::Curvature(const PoseTriad&, const TriadMotion& motion, const Vec3& t,
                                     const Vec3& m, const Vec3& chassis) const {
  const Vec3 dm = motion.gs + motion.Direction(t);
  const Vec3 ddm = t.z() * motion.a3;
  return (dm.squaredNorm() + (m - chassis).dot(ddm)) / length;
}

Vec3 DistanceConstraint::JointDerivative(const JointContext& at) const {
  const Vec3 d = at.point - at.chassis;
  const double l = length;
  return -d / l +
         (d.squaredNorm() + l * l) / (2.0 * l * l) * (at.design_point - at.design_chassis) / l;
}

double PointOnLineConstraint::Residual(const PoseTriad& triad, const Vec3& t, const Vec3& m,
                                       const Vec3& chassis, PoseRow* row) const {
  // F = n · w with w = C − M and n = a e1 + b e2 + c e1 × e2, both bilinear in the pose:
  //   ∂F/∂e1 = a w + c (e2 × w) − α n − γ (e2 × n),
  //   ∂F/∂e2 = b w + c (w × e1) − β n − γ (n × e1),  ∂F/∂G_s = −n − ∂F/∂e1 − ∂F/∂e2.
  const Vec3& k = normal_triad;
  const Vec3 n = triad.Direction(k);
  const Vec3 w = chassis - m;
  if (row != nullptr) {
    row->gd = k.x() * w + k.z() * triad.e2.cross(w) - t.x() * n - t.z() * triad.e2.cross(n);
    row->g = k.y() * w + k.z() * w.cross(triad.e1) - t.y() * n - t.z() * n.cross(triad.e1);
    row->gs = -n - row->gd - row->g;
  }
  return n.dot(w);
}

double PointOnLineConstraint::RackTerm(const PoseTriad& triad, const Vec3&, const Vec3&,
                                       const Vec3& rack) const {
  return triad.Direction(normal_triad).dot(rack);
}

double PointOnLineConstraint::Curvature(const PoseTriad& triad, const TriadMotion& motion,
                                        const Vec3& t, const Vec3& m, const Vec3& chassis) const {
  const Vec3& k = normal_triad;
  const Vec3 n = triad.Direction(k);
  const Vec3 dn = motion.Direction(k);
  const Vec3 ddn = k.z() * motion.a3;
  const Vec3 dm = motion.gs + motion.Direction(t);
  const Vec3 ddm = t.z() * motion.a3;
  return ddn.dot(chassis - m) - 2.0 * dn.dot(dm) - n.dot(ddm);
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

double PositionConstraint::ResidualAt(const CarrierPose& pose, double rack_mm) const {
  const PoseTriad pose_triad(pose);
  const Vec3 m = pose_triad.Point(triad);
  const Vec3 at = ChassisAt(rack_mm);
  return std::visit([&](const auto& k) { return k.Residual(pose_triad, triad, m, at, nullptr); },
                    kind);
}

}  // namespace suspopt
