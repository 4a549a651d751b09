#include "core/kinematics/axle_sweep.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <utility>

#include "core/common/error.h"
#include "core/common/input_limits.h"
#include "core/kinematics/body_motion.h"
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

// The T-bar at each position both corners solved, from the design outwards, each from the pose
// before it; the solved range ends before the first position it cannot follow.
void SolveTBarAlong(const AxleMechanism& axle, const TBarInfo& bar, AxleSweepData& data) {
  data.t_bar.assign(data.path.size(), TBarPose{});
  const auto drops = [&](std::size_t i) {
    std::array<Vec3, 2> at;
    for (Side side : kSides) {
      const CarrierPose& pose = data.corners[IndexOf(side)].poses[i];
      at[IndexOf(side)] = BodyPointAt<double>(axle.corner(side), bar.drops[IndexOf(side)], pose.g,
                                              pose.gs, pose.gd);
    }
    return at;
  };
  const std::size_t design = data.path.design_index;
  const auto walk = [&](int direction, std::size_t& end) {
    const long stop = static_cast<long>(end);
    for (long i = static_cast<long>(design) + direction; direction > 0 ? i <= stop : i >= stop;
         i += direction) {
      const auto k = static_cast<std::size_t>(i);
      const auto pose =
          SolveTBar(bar, drops(k), data.t_bar[k - static_cast<std::size_t>(direction)]);
      if (!pose) {
        end = k - static_cast<std::size_t>(direction);
        std::ostringstream text;
        text << "the T-bar '" << bar.name << "' cannot follow the corners at position " << k + 1
             << " of " << data.path.size() << " (travel " << data.path.positions[k].travel_left_mm
             << " mm left, " << data.path.positions[k].travel_right_mm
             << " mm right): its drop links at a dead point or out of reach";
        if (data.t_bar_failure.empty()) data.t_bar_failure = text.str();
        return;
      }
      data.t_bar[k] = *pose;
    }
  };
  walk(+1, data.last_solved);
  walk(-1, data.first_solved);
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
  if (positions.size() > limits::kMaxSweepPositions) {
    throw InputError(std::to_string(positions.size()) + " positions, more than the " +
                         std::to_string(limits::kMaxSweepPositions) + " a sweep may have",
                     "sweep");
  }
  const auto finite = [](const AxleInput& p) {
    return std::isfinite(p.travel_left_mm) && std::isfinite(p.travel_right_mm) &&
           std::isfinite(p.rack_mm);
  };
  if (!std::all_of(positions.begin(), positions.end(), finite)) {
    throw InputError("an axle position's input is not finite", "sweep");
  }
  const auto design = std::find_if(positions.begin(), positions.end(),
                                   [](const AxleInput& p) { return p.is_design(); });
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
  const char* position = path.kind == "table" ? "row" : "position";
  // The axle's inputs at position i, as the table's columns name them.
  const auto at = [&](std::size_t i) {
    const AxleInput& p = path.positions[i];
    std::ostringstream text;
    text << "travel_mm_left " << p.travel_left_mm + 0.0 << ", travel_mm_right "
         << p.travel_right_mm + 0.0 << ", rack_mm " << p.rack_mm + 0.0;
    return text.str();
  };
  bool first = true;
  for (Side side : kSides) {
    const SweepData& sweep = corners[IndexOf(side)];
    if (sweep.complete()) continue;
    out << (first ? "" : "; ") << "the " << NameOf(side) << " corner reached " << position << "s "
        << sweep.first_solved + 1 << " to " << sweep.last_solved + 1 << " of " << path.size();
    for (const SweepEnd* end : {&sweep.rebound, &sweep.bump}) {
      if (end->complete) continue;
      out << "; at " << position << " " << end->failed_index + 1 << " (" << at(end->failed_index)
          << "): " << end->Failure();
    }
    first = false;
  }
  if (!t_bar_failure.empty()) {
    out << (first ? "" : "; ") << t_bar_failure;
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
  data.t_bar_failure.clear();
  if (axle.t_bar() && data.design_solved()) SolveTBarAlong(axle, *axle.t_bar(), data);
}

}  // namespace suspopt
