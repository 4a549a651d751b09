#include "core/kinematics/axle_roll.h"

#include <Eigen/LU>
#include <array>
#include <cmath>
#include <sstream>
#include <string>
#include <utility>

#include "core/common/error.h"
#include "core/kinematics/axle_quantities.h"
#include "core/kinematics/channel.h"
#include "core/kinematics/geometry.h"
#include "core/kinematics/travel_grid.h"

namespace suspopt {
namespace {

constexpr int kMaxIterations = 30;
constexpr double kRollTolerance = 1e-12 * kRadPerDeg;  // rad
constexpr double kHeaveTolerance = 1e-9;               // mm

// Both corners at the travels `z`, each from its pose in `poses` (updated): the road line with
// its derivatives along the two travels. Throws InputError when a corner does not assemble.
RoadLine Solve(const AxleMechanism& axle, const NewtonOptions& options, const Eigen::Vector2d& z,
               std::array<CarrierPose, 2>& poses, double degrees) {
  std::array<Vec3Of<AxleJet>, 2> contacts;
  for (Side side : kSides) {
    const Mechanism& m = axle.corner(side);
    const std::size_t s = IndexOf(side);
    PoseDerivatives derivatives;
    const PositionSolution solution =
        SolvePosition(m, m.design_pose().gs.z() + z(int(s)), options, &poses[s], &derivatives,
                      axle.InputsAt(side, 0.0));
    if (solution.status != PositionStatus::kConverged) {
      std::ostringstream text;
      text << "a roll of " << degrees << " deg: the " << NameOf(side) << " corner at travel "
           << z(int(s)) << " mm: " << ToString(solution.status);
      throw InputError(text.str(), "sweep");
    }
    contacts[s] = OnSide(ComputeWheelState(m, poses[s], derivatives).contact, side);
  }
  return RoadOf(axle.frame(), contacts[0], contacts[1]);
}

}  // namespace

AxlePath RollPath(const AxleMechanism& axle, const TravelRange& degrees,
                  const NewtonOptions& options) {
  if (!(std::abs(degrees.from) <= 45.0 && std::abs(degrees.to) <= 45.0)) {
    throw InputError("a body roll beyond ±45 deg", "sweep");
  }
  TravelGrid grid;
  try {
    grid = TravelGrid::FromRange(degrees);
  } catch (const InputError& e) {
    throw InputError(std::string("the roll range: ") + e.what(), "sweep");
  }
  AxlePath path{.kind = "roll_deg",
                .positions = std::vector<AxleInput>(grid.size()),
                .design_index = grid.design_index};
  const std::array<CarrierPose, 2> design{axle.corner(Side::kLeft).design_pose(),
                                          axle.corner(Side::kRight).design_pose()};
  std::array<CarrierPose, 2> poses = design;
  const RoadLine at_design = Solve(axle, options, Eigen::Vector2d::Zero(), poses, 0.0);
  for (int direction : {+1, -1}) {
    Eigen::Vector2d z = Eigen::Vector2d::Zero();
    poses = design;
    RoadLine road = at_design;
    for (long k = static_cast<long>(grid.design_index) + direction;
         k >= 0 && k < static_cast<long>(grid.size()); k += direction) {
      const double target = grid.travel[static_cast<std::size_t>(k)] * kRadPerDeg;
      for (int iteration = 0;; ++iteration) {
        const Eigen::Vector2d residual(road.roll.a - at_design.roll.a - target,
                                       road.heave.a - at_design.heave.a);
        if (std::abs(residual(0)) <= kRollTolerance && std::abs(residual(1)) <= kHeaveTolerance)
          break;
        if (iteration == kMaxIterations || !residual.allFinite()) {
          std::ostringstream text;
          text << "a roll of " << grid.travel[static_cast<std::size_t>(k)]
               << " deg: the travels did not converge (roll off by " << residual(0) * kDegPerRad
               << " deg, heave by " << residual(1) << " mm)";
          throw InputError(text.str(), "sweep");
        }
        Eigen::Matrix2d jacobian;
        jacobian << road.roll.v(0), road.roll.v(1), road.heave.v(0), road.heave.v(1);
        z -= jacobian.partialPivLu().solve(residual);
        road = Solve(axle, options, z, poses, grid.travel[static_cast<std::size_t>(k)]);
      }
      path.positions[static_cast<std::size_t>(k)] = AxleInput{z(0), z(1), 0.0};
    }
  }
  return path;
}

}  // namespace suspopt
