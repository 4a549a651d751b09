// Kinematic functions of the wheel at one pose and over a sweep (paper, eq. 1–3).
#pragma once

#include <algorithm>
#include <cmath>
#include <vector>

#include "core/kinematics/carrier_pose.h"
#include "core/kinematics/mechanism.h"
#include "core/kinematics/newton_sweep.h"

namespace suspopt {

struct WheelKinematics {
  // The paper's angles (eq. 1), radians: δ = atan((X_Gd − X_Gs)/(Y_Gd − Y_Gs)),
  // γ = atan((Z_Gd − Z_Gs)/(Y_Gd − Y_Gs)). They depend on the file's frame convention.
  double delta = 0.0;
  double gamma = 0.0;
  Vec3 wheel_center = Vec3::Zero();  // G_s
  // K: the lowest point of the wheel circle of radius r in the wheel mid-plane,
  // K = G_s − r·unit(e_z − (e_z·a) a), a the unit spin axis.
  Vec3 contact = Vec3::Zero();
  Vec3 spin_axis = Vec3::UnitY();  // unit, outboard
  // Conventional, frame-independent angles, radians, with o outboard, f forward, u up:
  // camber = atan2(−a·u, a·o) (+ = top of wheel leans outboard), toe = atan2(a·f, a·o) (+ =
  // toe-in).
  double camber = 0.0;
  double toe_in = 0.0;
};

// Evaluates the kinematic functions at `pose`.
WheelKinematics ComputeWheelKinematics(const Mechanism& mechanism, const CarrierPose& pose);

// Kinematic functions over the solved part of a sweep, one entry per solved position, ascending in
// travel, as variations from the design position: the paper's (eq. 2–3, which its method imposes;
// their signs depend on the file's frame and the wheel's side), d_delta = δ − δ⁰,
// d_gamma = γ − γ⁰, dE = Y_K − Y_K⁰ (track), dL = X_K − X_K⁰ (wheelbase); and the conventional
// ones of docs/conventions.md, the same on either side: d_toe (+ = more toe-in), d_camber (+ = top
// further outboard), radians; d_track = (K − K⁰)·o (+ = outboard), d_wheelbase = (K − K⁰)·f (+ =
// forward), mm.
struct KinematicCurves {
  std::vector<double> travel;
  std::vector<WheelKinematics> wheel;
  std::vector<double> d_delta;
  std::vector<double> d_gamma;
  std::vector<double> dE;
  std::vector<double> dL;
  std::vector<double> d_toe;
  std::vector<double> d_camber;
  std::vector<double> d_track;
  std::vector<double> d_wheelbase;
  std::vector<double> max_residual_mm;
  std::vector<int> iterations;

  std::size_t size() const { return travel.size(); }
};

// Requires a sweep whose design position converged.
KinematicCurves ComputeKinematicCurves(const Mechanism& mechanism, const SweepData& sweep);

// The largest |value| of a curve (0 for an empty one): a criterion's variation over the travel.
inline double MaxAbsVariation(const std::vector<double>& curve) {
  double largest = 0.0;
  for (double v : curve) largest = std::max(largest, std::abs(v));
  return largest;
}

}  // namespace suspopt
