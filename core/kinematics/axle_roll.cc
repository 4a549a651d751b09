#include "core/kinematics/axle_roll.h"

#include <Eigen/LU>
#include <array>
#include <cmath>
#include <optional>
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

// Both corners at their last solved travels, poses and pose velocities: what a step on the
// travels starts from.
struct Corners {
  Eigen::Vector2d z = Eigen::Vector2d::Zero();
  std::array<CarrierPose, 2> poses;
  std::array<CarrierPose, 2> velocities{};
  RoadLine road{};
};

// Both corners at the travels `z`, each from its pose in `from` carried along its velocity (a
// first-order guess): the road line with its derivatives along the two travels. nullopt when a
// corner does not assemble there (`failure` says why).
std::optional<Corners> Solve(const AxleMechanism& axle, const NewtonOptions& options,
                             const Corners& from, const Eigen::Vector2d& z, std::string* failure) {
  Corners to = from;
  to.z = z;
  std::array<Vec3Of<AxleJet>, 2> contacts;
  for (Side side : kSides) {
    const Mechanism& m = axle.corner(side);
    const std::size_t s = IndexOf(side);
    const double dz = z(static_cast<int>(s)) - from.z(static_cast<int>(s));
    CarrierPose& pose = to.poses[s];
    const CarrierPose& v = from.velocities[s];
    pose.g += dz * v.g;
    pose.gs += dz * v.gs;
    pose.gd += dz * v.gd;
    PoseDerivatives derivatives;
    const PositionSolution solution =
        SolvePosition(m, m.design_pose().gs.z() + z(static_cast<int>(s)), options, &pose,
                      &derivatives, axle.InputsAt(side, 0.0));
    if (solution.status != PositionStatus::kConverged) {
      std::ostringstream text;
      text << "the " << NameOf(side) << " corner at travel " << z(static_cast<int>(s))
           << " mm: " << ToString(solution.status);
      *failure = text.str();
      return std::nullopt;
    }
    to.velocities[s] = derivatives.velocity;
    contacts[s] = OnSide(ComputeWheelState(m, pose, derivatives).contact, side);
  }
  to.road = RoadOf(axle.frame(), contacts[0], contacts[1]);
  return to;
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
  for (Side side : kSides) {
    path.poses[IndexOf(side)].assign(grid.size(), axle.corner(side).design_pose());
  }
  std::string failure;
  Corners start{
      .poses = {axle.corner(Side::kLeft).design_pose(), axle.corner(Side::kRight).design_pose()}};
  const std::optional<Corners> design =
      Solve(axle, options, start, Eigen::Vector2d::Zero(), &failure);
  if (!design) throw InputError("the design position: " + failure, "sweep");
  const RoadLine& at_design = design->road;
  for (int direction : {+1, -1}) {
    Corners at = *design;
    for (long k = static_cast<long>(grid.design_index) + direction;
         k >= 0 && k < static_cast<long>(grid.size()); k += direction) {
      const double degrees = grid.travel[static_cast<std::size_t>(k)];
      const auto fail = [&](const std::string& why) {
        std::ostringstream text;
        text << "a roll of " << degrees << " deg: " << why;
        throw InputError(text.str(), "sweep");
      };
      for (int iteration = 0;; ++iteration) {
        const Eigen::Vector2d residual(at.road.roll.a - at_design.roll.a - degrees * kRadPerDeg,
                                       at.road.heave.a - at_design.heave.a);
        if (std::abs(residual(0)) <= kRollTolerance && std::abs(residual(1)) <= kHeaveTolerance)
          break;
        if (iteration == kMaxIterations || !residual.allFinite()) {
          std::ostringstream text;
          text << "the travels did not converge (roll off by " << residual(0) * kDegPerRad
               << " deg, heave by " << residual(1) << " mm)";
          fail(text.str());
        }
        Eigen::Matrix2d jacobian;
        jacobian << at.road.roll.v(0), at.road.roll.v(1), at.road.heave.v(0), at.road.heave.v(1);
        const Eigen::Vector2d step = -jacobian.partialPivLu().solve(residual);
        // A step the corners cannot follow is halved: a large roll step leaves the corners'
        // Newton too far from its start.
        std::optional<Corners> next;
        for (double fraction = 1.0; !next && fraction >= 1.0 / 64.0; fraction /= 2.0) {
          next = Solve(axle, options, at, at.z + fraction * step, &failure);
        }
        if (!next) fail(failure);
        at = std::move(*next);
      }
      path.positions[static_cast<std::size_t>(k)] = AxleInput{at.z(0), at.z(1), 0.0};
      for (Side side : kSides) {
        path.poses[IndexOf(side)][static_cast<std::size_t>(k)] = at.poses[IndexOf(side)];
      }
    }
  }
  return path;
}

}  // namespace suspopt
