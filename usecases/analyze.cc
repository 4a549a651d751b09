#include "usecases/analyze.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "core/common/error.h"
#include "core/io/axle_sweep_table.h"
#include "core/kinematics/ackermann.h"
#include "core/kinematics/axle_roll.h"

namespace suspopt {
namespace {

std::string DesignFailure(const SweepData& sweep) {
  return "the design position does not solve: " + ToString(sweep.bump.failure.status);
}

// The rows of `table` whose rack lies in [from, to].
ChannelTable RowsInRackRange(const ChannelTable& table, const TravelRange& range) {
  ChannelTable rows = table;
  rows.travel.clear();
  rows.rack.clear();
  rows.max_residual_mm.clear();
  rows.iterations.clear();
  for (auto& column : rows.columns) column.clear();
  for (std::size_t i = 0; i < table.size(); ++i) {
    if (table.rack[i] < range.from - 1e-9 || table.rack[i] > range.to + 1e-9) continue;
    rows.travel.push_back(table.travel[i]);
    rows.rack.push_back(table.rack[i]);
    rows.max_residual_mm.push_back(table.max_residual_mm[i]);
    rows.iterations.push_back(table.iterations[i]);
    for (std::size_t c = 0; c < table.columns.size(); ++c) {
      rows.columns[c].push_back(table.columns[c][i]);
    }
  }
  return rows;
}

}  // namespace

std::string TravelAnalysis::failure() const {
  if (!sweep.design_solved) return DesignFailure(sweep);
  return sweep.complete() ? std::string() : sweep.Describe();
}

TravelAnalysis AnalyzeTravel(const Mechanism& mechanism, const AnalyzeSpec& spec) {
  TravelAnalysis analysis{.sweep = SweepData(TravelGrid::FromRange(mechanism.description().travel),
                                             /*with_velocities=*/spec.with_channels),
                          .curves = {},
                          .channels = std::nullopt};
  RunSweep(mechanism, spec.newton, analysis.sweep);
  if (!analysis.sweep.design_solved) return analysis;
  analysis.curves = ComputeKinematicCurves(mechanism, analysis.sweep);
  if (spec.with_channels) {
    analysis.channels =
        ComputeChannelTable(mechanism, analysis.sweep, ApplicableChannels(mechanism));
  }
  return analysis;
}

SteeringAnalysis AnalyzeSteering(const Mechanism& mechanism, const SteeringSpec& spec) {
  if (!mechanism.steering()) {
    throw InputError(mechanism.name() + ": the steering analysis needs a steering block");
  }
  const TravelRange requested = spec.rack.value_or(mechanism.description().steering->travel);
  const double reach = std::max(-requested.from, requested.to);
  SweepData rack(TravelGrid::FromRange({-reach, reach, requested.step}), /*with_velocities=*/true);
  rack.input = SweepInput::kDriver;
  rack.driver = mechanism.rack_driver();
  RunSweep(mechanism, spec.newton, rack);
  SteeringAnalysis analysis;
  if (!rack.design_solved) {
    analysis.complete = false;
    analysis.failure = DesignFailure(rack);
    return analysis;
  }
  analysis.design_solved = true;
  const std::vector<Channel> channels = ApplicableChannels(mechanism);
  ChannelTable all = ComputeChannelTable(mechanism, rack, channels);
  const double reached_from = rack.grid.travel[rack.first_solved];
  const double reached_to = rack.grid.travel[rack.last_solved];
  if (reached_from > requested.from + 1e-9 || reached_to < requested.to - 1e-9) {
    analysis.complete = false;
    analysis.failure = rack.Describe();
  }
  if (spec.travel_grid) {
    // One travel sweep per rack position; the design row of each is its rack sweep position.
    std::optional<ChannelTable> grid;
    for (std::size_t k = rack.first_solved; k <= rack.last_solved; ++k) {
      SweepData sweep(TravelGrid::FromRange(mechanism.description().travel), true);
      sweep.inputs = mechanism.RackAt(rack.grid.travel[k]);
      sweep.start = rack.poses[k];
      RunSweep(mechanism, spec.newton, sweep);
      if (!sweep.complete() && analysis.complete) {
        analysis.complete = false;
        analysis.failure =
            "at rack " + std::to_string(rack.grid.travel[k]) + " mm: " + sweep.Describe();
      }
      if (!sweep.design_solved) continue;
      const ChannelTable table = ComputeChannelTable(mechanism, sweep, channels);
      if (grid) {
        grid->Append(table);
      } else {
        grid = table;
      }
    }
    all = grid.value_or(ChannelTable());
  }
  analysis.rows = RowsInRackRange(all, requested);
  if (mechanism.vehicle() && mechanism.vehicle()->track) {
    AddAckermannColumn(mechanism, all, analysis.rows);
  }
  return analysis;
}

void WriteSteeringTable(const Mechanism& mechanism, const ChannelTable& table, double every_mm,
                        std::ostream& out) {
  char line[256];
  out << mechanism.name() << ": steering over the rack travel\n";
  std::snprintf(line, sizeof line, "%9s %9s %10s %10s %10s %10s\n", "travel", "rack", "steer",
                "toe", "camber", "ackermann");
  out << line;
  std::snprintf(line, sizeof line, "%9s %9s %10s %10s %10s %10s\n", "mm", "mm", "deg", "deg", "deg",
                "%");
  out << line;
  const bool ackermann = !table.channels.empty() && table.channels.back().name == "ackermann_pct";
  for (std::size_t i = 0; i < table.size(); ++i) {
    const double phase = std::remainder(table.rack[i], every_mm);
    const bool end = i == 0 || i + 1 == table.size() || table.travel[i] != table.travel[i - 1] ||
                     table.travel[i] != table.travel[i + 1];
    if (!end && std::abs(phase) > 1e-9) continue;
    std::snprintf(line, sizeof line, "%9.2f %9.2f %10.4f %10.4f %10.4f %10.2f\n", table.travel[i],
                  table.rack[i], table.column("steer_deg")[i], table.column("toe_deg")[i],
                  table.column("camber_deg")[i],
                  ackermann ? table.columns.back()[i] : std::numeric_limits<double>::quiet_NaN());
    out << line;
  }
}

AxleAnalysis AnalyzeAxle(const AxleMechanism& axle, AxlePath path, const NewtonOptions& newton) {
  AxleAnalysis analysis{.sweep = AxleSweepData(std::move(path), /*with_velocities=*/true)};
  RunAxleSweep(axle, newton, analysis.sweep);
  if (analysis.design_solved()) analysis.table = ComputeAxleTable(axle, analysis.sweep);
  return analysis;
}

bool IsAxleSweepKind(std::string_view sweep) {
  return sweep == "bump" || sweep == "roll" || sweep == "steer";
}

AxlePath AxlePathOf(const AxleMechanism& axle, const AxleSweepSpec& spec,
                    const std::string& source) {
  if (spec.roll_deg && spec.sweep != "roll") {
    throw InputError(source + ": roll gives the angles of the sweep \"roll\"", "sweep");
  }
  const MechanismDescription& left = axle.corner(Side::kLeft).description();
  const TravelRange travel = spec.travel.value_or(left.travel);
  if (spec.sweep == "bump") return AxlePath::Bump(travel);
  if (spec.sweep == "roll") {
    if (!spec.roll_deg) return AxlePath::Roll(travel);
    try {
      return RollPath(axle, *spec.roll_deg, spec.newton);
    } catch (const InputError& e) {
      throw InputError(source + ": " + e.what(), e.key());
    }
  }
  if (spec.sweep == "steer") {
    if (!axle.steers()) {
      throw InputError(source + ": a steer sweep needs a steering block (a rack)", "sweep");
    }
    return AxlePath::Steer(spec.rack.value_or(left.steering->travel));
  }
  return ReadAxleSweepTable(spec.sweep, axle.steers());
}

}  // namespace suspopt
