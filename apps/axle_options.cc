#include "apps/axle_options.h"

#include <sstream>

#include "apps/option_checks.h"
#include "apps/travel_option.h"
#include "core/common/error.h"
#include "core/common/names.h"

namespace suspopt::cli {
namespace {

std::vector<std::string> GroupNames() {
  std::vector<std::string> names;
  for (AxlePointGroup group : kAxlePointGroups) names.emplace_back(NameOf(group));
  return names;
}

}  // namespace

void ApplyPoints(const AxlePointOptions& points, AxleDesignSpec* design) {
  if (!points.vary.empty()) {
    design->groups.clear();
    for (const std::string& name : points.vary) {
      design->groups.push_back(*AxlePointGroupNamed(name));
    }
  }
  design->half_width_mm = points.half_width_mm;
  design->move_tolerance_mm = points.move_tolerance_mm;
}

void AddAxlePointOptions(CLI::App* cmd, AxlePointOptions* options) {
  AddListOption(cmd, "--vary", &options->vary,
                "Axle: the points that move: joints, rockers, dampers, bars (optimize: all; "
                "identify: joints)",
                GroupNames());
  cmd->add_option("--sides", options->sides,
                  "Axle: mirrored (the right corner stays the left's mirror) or free")
      ->check(CLI::IsMember({"mirrored", "free"}))
      ->capture_default_str();
  cmd->add_option("--half-width", options->half_width_mm,
                  "Axle: the envelope of every point without the file's, ± mm")
      ->check(FiniteNumber(0.0, 500.0))
      ->capture_default_str();
  cmd->add_option("--move-tolerance", options->move_tolerance_mm,
                  "Axle: each coordinate's move from the design, in mm, counts as a residual of "
                  "this tolerance (the least moved of equally good designs; 0: off)")
      ->check(CLI::Validator(
          [](std::string& text) -> std::string {
            double value = 0.0;
            if (!ParseDecimal(text, &value)) return "expected a number of mm, got " + Quoted(text);
            if (value == 0.0 || (value >= kMinAxleTolerance && value <= kMaxAxleFactor)) return {};
            std::ostringstream out;
            out << "the value " << value << " is neither 0 (off) nor in [" << kMinAxleTolerance
                << ", " << kMaxAxleFactor << "] mm";
            return out.str();
          },
          "0 or MM in [1e-9, 1e5]"))
      ->capture_default_str();
}

void AddAxleOptimizeOptions(CLI::App* cmd, AxleOptimizeOptions* options) {
  AddListOption(cmd, "--target", &options->targets,
                "An axle file's targets (docs/axles.md \"Optimising an axle\"): "
                "SWEEP:COLUMN=AIM[/TOLERANCE], SWEEP bump, roll or steer, COLUMN any of the axle "
                "table's, AIM a number, design (no change), initial (hold) or "
                "[NUMBER+]NUMBER*COLUMN");
  AddAxlePointOptions(cmd, &options->points);
  cmd->add_option("--bump", options->bump, "Axle: the bump sweep's travel, FROM:TO:STEP mm")
      ->check(TravelValue());
  cmd->add_option("--roll", options->roll,
                  "Axle: the roll sweep's left travel (the right's is opposite), FROM:TO:STEP mm")
      ->check(TravelValue());
  cmd->add_option("--steer", options->steer, "Axle: the steer sweep's rack, FROM:TO:STEP mm")
      ->check(TravelValue());
}

AxleDesignSpec AxleDesignSpecOf(const AxleOptimizeOptions& options) {
  AxleDesignSpec design;
  for (const std::string& item : options.targets) {
    try {
      design.targets.push_back(ParseAxleTarget(item));
    } catch (const InputError& e) {
      throw UsageError(std::string("--target: ") + e.what());
    }
  }
  ApplyPoints(options.points, &design);
  if (!options.bump.empty()) design.ranges.bump = ParseTravelOption(options.bump);
  if (!options.roll.empty()) design.ranges.roll = ParseTravelOption(options.roll);
  if (!options.steer.empty()) design.ranges.steer = ParseTravelOption(options.steer);
  return design;
}

}  // namespace suspopt::cli
