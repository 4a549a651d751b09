#include "core/kinematics/constraint_equations.h"

#include "core/kinematics/carrier_frame.h"

namespace suspopt {
namespace {

// Row of a distance equation between two free points a and b: (a − b)ᵀ / d on a, the opposite on b.
template <typename Row>
void DistanceRow(const Vec3& a, const Vec3& b, double d, int col_a, int col_b, double* residual,
                 Row&& row) {
  const Vec3 diff = a - b;
  *residual = (diff.squaredNorm() - d * d) / (2.0 * d);
  row.setZero();
  row.template segment<3>(col_a) = diff / d;
  row.template segment<3>(col_b) = -diff / d;
}

}  // namespace

void EvaluateConstraintEquations(const Mechanism& mechanism, const CarrierPose& pose,
                                 ConstraintResidual* residual, ConstraintJacobian* jacobian,
                                 double rack_mm) {
  constexpr int kG = 0, kGs = 3, kGd = 6;
  const RigidBodyDistances& rigid = mechanism.rigid_distances();
  ConstraintResidual& f = *residual;
  if (jacobian != nullptr) {
    ConstraintJacobian& j = *jacobian;
    DistanceRow(pose.g, pose.gd, rigid.g_gd, kG, kGd, &f(0), j.row(0));
    DistanceRow(pose.g, pose.gs, rigid.g_gs, kG, kGs, &f(1), j.row(1));
    DistanceRow(pose.gd, pose.gs, rigid.gd_gs, kGd, kGs, &f(2), j.row(2));
  } else {
    f(0) = ((pose.g - pose.gd).squaredNorm() - rigid.g_gd * rigid.g_gd) / (2.0 * rigid.g_gd);
    f(1) = ((pose.g - pose.gs).squaredNorm() - rigid.g_gs * rigid.g_gs) / (2.0 * rigid.g_gs);
    f(2) = ((pose.gd - pose.gs).squaredNorm() - rigid.gd_gs * rigid.gd_gs) / (2.0 * rigid.gd_gs);
  }
  const Vec3 e1 = pose.gd - pose.gs;
  const Vec3 e2 = pose.g - pose.gs;
  const Vec3 e3 = e1.cross(e2);
  int row = 3;
  for (const PositionConstraint& c : mechanism.constraints()) {
    const Vec3& t = c.triad;
    const Vec3 m = pose.gs + t.x() * e1 + t.y() * e2 + t.z() * e3;
    const Vec3 chassis = c.chassis + rack_mm * c.rack_direction;
    if (c.kind == PositionConstraint::Kind::kDistance) {
      const Vec3 diff = m - chassis;
      f(row) = (diff.squaredNorm() - c.length * c.length) / (2.0 * c.length);
      if (jacobian != nullptr) {
        // With w = (M − C)/l and M = G_s + α e1 + β e2 + γ e1 × e2:
        //   ∂F/∂G = β w + γ (w × e1),  ∂F/∂G_d = α w − γ (w × e2),  ∂F/∂G_s = w − ∂F/∂G − ∂F/∂G_d.
        const Vec3 w = diff / c.length;
        const Vec3 d_g = t.y() * w + t.z() * w.cross(e1);
        const Vec3 d_gd = t.x() * w - t.z() * w.cross(e2);
        auto j = jacobian->row(row);
        j.segment<3>(kG) = d_g;
        j.segment<3>(kGd) = d_gd;
        j.segment<3>(kGs) = w - d_g - d_gd;
      }
    } else {
      // F = n · w with w = C − M and n = a e1 + b e2 + c e1 × e2, both bilinear in the pose:
      //   ∂F/∂e1 = a w + c (e2 × w) − α n − γ (e2 × n),
      //   ∂F/∂e2 = b w + c (w × e1) − β n − γ (n × e1),  ∂F/∂G_s = −n − ∂F/∂e1 − ∂F/∂e2.
      const Vec3& k = c.normal_triad;
      const Vec3 n = k.x() * e1 + k.y() * e2 + k.z() * e3;
      const Vec3 w = chassis - m;
      f(row) = n.dot(w);
      if (jacobian != nullptr) {
        const Vec3 d_e1 = k.x() * w + k.z() * e2.cross(w) - t.x() * n - t.z() * e2.cross(n);
        const Vec3 d_e2 = k.y() * w + k.z() * w.cross(e1) - t.y() * n - t.z() * n.cross(e1);
        auto j = jacobian->row(row);
        j.segment<3>(kGd) = d_e1;
        j.segment<3>(kG) = d_e2;
        j.segment<3>(kGs) = -n - d_e1 - d_e2;
      }
    }
    ++row;
  }
}

ConstraintResidual RackColumn(const Mechanism& mechanism, const CarrierPose& pose, double rack_mm) {
  ConstraintResidual column = ConstraintResidual::Zero();
  int row = 3;
  for (const PositionConstraint& c : mechanism.constraints()) {
    if (!c.rack_direction.isZero()) {
      const Vec3 m = PointFromTriad(pose, c.triad);
      const Vec3 chassis = c.chassis + rack_mm * c.rack_direction;
      column(row) = c.kind == PositionConstraint::Kind::kDistance
                        ? -(m - chassis).dot(c.rack_direction) / c.length
                        : (c.normal_triad.x() * (pose.gd - pose.gs) +
                           c.normal_triad.y() * (pose.g - pose.gs) +
                           c.normal_triad.z() * (pose.gd - pose.gs).cross(pose.g - pose.gs))
                              .dot(c.rack_direction);
    }
    ++row;
  }
  return column;
}

ConstraintResidual ConstraintCurvature(const Mechanism& mechanism, const CarrierPose& pose,
                                       const CarrierPose& v, double rack_mm) {
  ConstraintResidual curvature;
  const RigidBodyDistances& rigid = mechanism.rigid_distances();
  curvature(0) = (v.g - v.gd).squaredNorm() / rigid.g_gd;
  curvature(1) = (v.g - v.gs).squaredNorm() / rigid.g_gs;
  curvature(2) = (v.gd - v.gs).squaredNorm() / rigid.gd_gs;
  const Vec3 e1 = pose.gd - pose.gs, e2 = pose.g - pose.gs;
  const Vec3 v1 = v.gd - v.gs, v2 = v.g - v.gs;
  // Along v: e3 changes by v1 × e2 + e1 × v2 and curves by 2 v1 × v2.
  const Vec3 e3 = e1.cross(e2), v3 = v1.cross(e2) + e1.cross(v2), a3 = 2.0 * v1.cross(v2);
  int row = 3;
  for (const PositionConstraint& c : mechanism.constraints()) {
    const Vec3& t = c.triad;
    const Vec3 m = pose.gs + t.x() * e1 + t.y() * e2 + t.z() * e3;
    const Vec3 dm = v.gs + t.x() * v1 + t.y() * v2 + t.z() * v3;
    const Vec3 ddm = t.z() * a3;
    const Vec3 chassis = c.chassis + rack_mm * c.rack_direction;
    if (c.kind == PositionConstraint::Kind::kDistance) {
      curvature(row) = (dm.squaredNorm() + (m - chassis).dot(ddm)) / c.length;
    } else {
      const Vec3& k = c.normal_triad;
      const Vec3 n = k.x() * e1 + k.y() * e2 + k.z() * e3;
      const Vec3 dn = k.x() * v1 + k.y() * v2 + k.z() * v3;
      const Vec3 ddn = k.z() * a3;
      curvature(row) = ddn.dot(chassis - m) - 2.0 * dn.dot(dm) - n.dot(ddm);
    }
    ++row;
  }
  return curvature;
}

}  // namespace suspopt
