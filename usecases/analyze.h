// Kinematic analysis as a library call (docs/analysis.md): the Newton sweep over the wheel travel
// with the curves and channels the reports read, and the steering sweep over the rack, alone or as
// a travel × rack grid. What `suspopt analyze` runs; the command parses options into an
// AnalyzeSpec and prints the tables. It calls the kinematics layer only.
#pragma once

#include <optional>
#include <ostream>
#include <string>
#include <string_view>
#include <vector>

#include "core/common/error.h"
#include "core/kinematics/axle_mechanism.h"
#include "core/kinematics/axle_quantities.h"
#include "core/kinematics/axle_sweep.h"
#include "core/kinematics/channel.h"
#include "core/kinematics/kinematic_functions.h"
#include "core/kinematics/mechanism.h"
#include "core/kinematics/newton_sweep.h"
#include "core/kinematics/travel_grid.h"

namespace suspopt {

struct AnalyzeSpec {
  NewtonOptions newton = {};
  // Every channel that applies to the mechanism (ApplicableChannels), with the velocities the
  // rates need; otherwise only the paper's curves.
  bool with_channels = false;
};

// A sweep over the mechanism's travel. When the design position does not solve, curves and
// channels are empty and `failure` says why; a sweep that stopped early keeps what it solved.
struct TravelAnalysis {
  SweepData sweep;
  KinematicCurves curves;
  std::optional<ChannelTable> channels;  // with AnalyzeSpec::with_channels
  bool design_solved() const { return sweep.design_solved; }
  bool complete() const { return sweep.complete(); }
  // Why it is not complete: the design's status, or where and how the sweep stopped.
  std::string failure() const;
};

TravelAnalysis AnalyzeTravel(const Mechanism& mechanism, const AnalyzeSpec& spec);

struct SteeringSpec {
  NewtonOptions newton = {};
  // The rack range, mm; unset: the file's steering.travel. It is swept mirrored about 0 as well,
  // for the other wheel's angle (the Ackermann column).
  std::optional<TravelRange> rack = std::nullopt;
  // One travel sweep over the mechanism's travel per rack position, each started from the rack
  // sweep's pose: a travel × rack grid instead of the rack at design travel.
  bool travel_grid = false;
};

// The rows in the requested rack range, with every applicable channel and, when the vehicle gives
// a track, the Ackermann percentage.
struct SteeringAnalysis {
  bool design_solved = false;
  ChannelTable rows;
  bool complete = true;
  std::string failure;  // when the design does not solve or the sweep is not complete
};

// Throws InputError when the mechanism has no steering block.
SteeringAnalysis AnalyzeSteering(const Mechanism& mechanism, const SteeringSpec& spec);

// The steering table: travel, rack, steer, toe, camber and Ackermann, a row every `every_mm` of
// rack plus each sweep's ends.
void WriteSteeringTable(const Mechanism& mechanism, const ChannelTable& rows, double every_mm,
                        std::ostream& out);

// An axle's sweep along `path` (docs/axles.md): both corners solved position by position, and the
// axle's table over the positions both reached. When a corner's design position does not solve,
// the table is empty and `failure` says why; a sweep that stopped early keeps what it solved.
struct AxleAnalysis {
  AxleSweepData sweep;
  std::optional<AxleTable> table = std::nullopt;
  bool design_solved() const { return sweep.design_solved(); }
  bool complete() const { return sweep.complete(); }
  std::string failure() const { return sweep.Describe(); }
};

AxleAnalysis AnalyzeAxle(const AxleMechanism& axle, AxlePath path, const NewtonOptions& newton);

// An axle's sweep by name, as `analyze AXLE --sweep` and Python's Axle.analyze give it.
struct AxleSweepSpec {
  std::string sweep;  // "bump", "roll", "steer" or the path of a CSV table (AxleSweepOf)
  std::optional<TravelRange> travel = std::nullopt;  // bump, roll: unset, the left corner's
  std::optional<TravelRange> rack = std::nullopt;    // steer: unset, its steering.travel
  // roll: the body's roll in degrees (RollPath) instead of opposite travels.
  std::optional<TravelRange> roll_deg = std::nullopt;
  NewtonOptions newton = {};
};

// Whether `sweep` names a sweep ("bump", "roll", "steer") rather than a table's file.
bool IsAxleSweepKind(std::string_view sweep);

// The path `spec` names. `source` (the axle's file or name) heads the messages of the axle's own
// refusals. Throws InputError for roll angles with another sweep, a steer sweep of an axle
// without a rack, a roll the axle cannot reach (RollPath), a bad range (TravelGrid) and a table's
// errors (ReadAxleSweepTable, which name the table).
AxlePath AxlePathOf(const AxleMechanism& axle, const AxleSweepSpec& spec,
                    const std::string& source);

}  // namespace suspopt
