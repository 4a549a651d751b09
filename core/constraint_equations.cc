#include "core/constraint_equations.h"

#include "core/carrier_frame.h"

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
                                 ConstraintResidual* residual, ConstraintJacobian* jacobian) {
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
  for (const DistanceConstraint& c : mechanism.constraints()) {
    const Vec3& t = c.triad;
    const Vec3 m = pose.gs + t.x() * e1 + t.y() * e2 + t.z() * e3;
    const Vec3 diff = m - c.chassis;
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
    ++row;
  }
}

}  // namespace suspopt
