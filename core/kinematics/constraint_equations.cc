#include "core/kinematics/constraint_equations.h"

#include <variant>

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
                                 const DriverValues& inputs) {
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
  const PoseTriad triad(pose);
  int row = 3;
  for (const PositionConstraint& c : mechanism.constraints()) {
    const Vec3 m = triad.Point(c.triad);
    const Vec3 chassis = c.ChassisAt(inputs);
    if (jacobian == nullptr) {
      f(row) = std::visit(
          [&](const auto& kind) { return kind.Residual(triad, c.triad, m, chassis, nullptr); },
          c.kind);
    } else {
      PoseRow derivative;
      f(row) = std::visit(
          [&](const auto& kind) { return kind.Residual(triad, c.triad, m, chassis, &derivative); },
          c.kind);
      auto j = jacobian->row(row);
      j.segment<3>(kG) = derivative.g;
      j.segment<3>(kGs) = derivative.gs;
      j.segment<3>(kGd) = derivative.gd;
    }
    ++row;
  }
}

ConstraintResidual DriverColumn(const Mechanism& mechanism, const CarrierPose& pose,
                                const DriverValues& inputs, int driver) {
  ConstraintResidual column = ConstraintResidual::Zero();
  const PoseTriad triad(pose);
  int row = 3;
  for (const PositionConstraint& c : mechanism.constraints()) {
    if (driver >= 0 && c.driver == driver) {
      const Vec3 m = triad.Point(c.triad);
      const Vec3 chassis = c.ChassisAt(inputs);
      column(row) = std::visit(
          [&](const auto& kind) { return kind.DriverTerm(triad, m, chassis, c.driver_direction); },
          c.kind);
    }
    ++row;
  }
  return column;
}

ConstraintResidual ConstraintCurvature(const Mechanism& mechanism, const CarrierPose& pose,
                                       const CarrierPose& v, const DriverValues& inputs) {
  ConstraintResidual curvature;
  const RigidBodyDistances& rigid = mechanism.rigid_distances();
  curvature(0) = (v.g - v.gd).squaredNorm() / rigid.g_gd;
  curvature(1) = (v.g - v.gs).squaredNorm() / rigid.g_gs;
  curvature(2) = (v.gd - v.gs).squaredNorm() / rigid.gd_gs;
  const PoseTriad triad(pose);
  const TriadMotion motion(triad, v);
  int row = 3;
  for (const PositionConstraint& c : mechanism.constraints()) {
    const Vec3 m = triad.Point(c.triad);
    const Vec3 chassis = c.ChassisAt(inputs);
    curvature(row) = std::visit(
        [&](const auto& kind) { return kind.Curvature(triad, motion, c.triad, m, chassis); },
        c.kind);
    ++row;
  }
  return curvature;
}

}  // namespace suspopt
