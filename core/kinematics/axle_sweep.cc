#include "core/kinematics/axle_sweep.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <utility>

#include "core/common/error.h"
#include "core/kinematics/travel_grid.h"

namespace suspopt {
namespace {

// The path of a grid over one range: each grid value mapped to an axle input.
template <typename Map>
AxlePath OverRange(std::string kind, const TravelRange& range, Map map) {
  const TravelGrid grid = TravelGrid::FromRange(range);
  AxlePath path{.kind = std::move(kind), .design_index = grid.design_index};
  path.positions.reserve(grid.size());
  for (double t : grid.travel) path.positions.push_back(map(t));
  return path;
}

// One corner's sweep along the path: the grid's parameter is the position's offset from design,
// so the predictors extrapolate along the path.
SweepData CornerSweep(const AxlePath& path, bool with_velocities) {
  TravelGrid grid;
  grid.design_index = path.design_index;
  grid.travel.reserve(path.size());
  for (std::size_t i = 0; i < path.size(); ++i) {
    grid.travel.push_back(static_cast<double>(i) - static_cast<double>(path.design_index));
  }
  SweepData data(std::move(grid), with_velocities);
  data.input = SweepInput::kPath;
  data.path_travel.resize(path.size());
  data.path_inputs.resize(path.size());
  return data;
}

}  // namespace

AxlePath AxlePath::Bump(const TravelRange& range) {
  return OverRange("bump", range, [](double t) { return AxleInput{t, t, 0.0}; });
}
AxlePath AxlePath::Roll(const TravelRange& range) {
  return OverRange("roll", range, [](double t) { return AxleInput{t, -t, 0.0}; });
}
AxlePath AxlePath::Steer(const TravelRange& range) {
  return OverRange("steer", range, [](double t) { return AxleInput{0.0, 0.0, t}; });
}

AxlePath AxlePath::Of(std::string kind, std::vector<AxleInput> positions) {
  const auto finite = [](const AxleInput& p) {
    return std::isfinite(p.travel_left_mm) && std::isfinite(p.travel_right_mm) &&
           std::isfinite(p.rack_mm);
  };
  if (!std::all_of(positions.begin(), positions.end(), finite)) {
    throw InputError("an axle position's input is not finite", "sweep");
  }
  const auto design = std::find_if(positions.begin(), positions.end(), [](const AxleInput& p) {
    return p.travel_left_mm == 0.0 && p.travel_right_mm == 0.0 && p.rack_mm == 0.0;
  });
  if (design == positions.end()) {
    throw InputError(
        "no position is the design position (both travels and the rack 0): an "
        "axle sweep starts there",
        "sweep");
  }
  const auto index = static_cast<std::size_t>(design - positions.begin());
  return AxlePath{
      .kind = std::move(kind), .positions = std::move(positions), .design_index = index};
}

AxleSweepData::AxleSweepData(AxlePath axle_path, bool with_velocities)
    : path(std::move(axle_path)),
      corners{CornerSweep(path, with_velocities), CornerSweep(path, with_velocities)},
      first_solved(path.design_index),
      last_solved(path.design_index) {}

std::string AxleSweepData::Describe() const {
  std::ostringstream out;
  bool first = true;
  for (Side side : kSides) {
    const SweepData& sweep = corners[IndexOf(side)];
    if (sweep.complete()) continue;
    out << (first ? "" : "; ") << "the " << NameOf(side) << " corner " << sweep.Describe();
    first = false;
  }
  if (first) out << "complete";
  return out.str();
}

void RunAxleSweep(const AxleMechanism& axle, const NewtonOptions& options, AxleSweepData& data) {
  for (Side side : kSides) {
    SweepData& sweep = data.corners[IndexOf(side)];
    for (std::size_t i = 0; i < data.path.size(); ++i) {
      const AxleInput& p = data.path.positions[i];
      sweep.path_travel[i] = side == Side::kLeft ? p.travel_left_mm : p.travel_right_mm;
      sweep.path_inputs[i] = axle.InputsAt(side, p.rack_mm);
    }
    sweep.path_guesses = data.path.poses[IndexOf(side)];
    RunSweep(axle.corner(side), options, sweep);
  }
  data.first_solved = std::max(data.corners[0].first_solved, data.corners[1].first_solved);
  data.last_solved = std::min(data.corners[0].last_solved, data.corners[1].last_solved);
}

}  // namespace suspopt
