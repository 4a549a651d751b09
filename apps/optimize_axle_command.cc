#include "apps/optimize_axle_command.h"

#include <filesystem>
#include <iostream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <utility>

#include "apps/exit_codes.h"
#include "apps/option_checks.h"
#include "apps/travel_option.h"
#include "core/common/error.h"
#include "core/common/names.h"
#include "core/io/csv_table.h"
#include "core/io/mechanism_file.h"
#include "core/io/output_file.h"
#include "usecases/optimize_axle.h"

namespace suspopt::cli {
namespace {

std::vector<std::string> GroupNames() {
  std::vector<std::string> names;
  for (AxlePointGroup group : kAxlePointGroups) names.emplace_back(NameOf(group));
  return names;
}

// --vary and --half-width into `design`.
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

// The spec of what both commands share: the sides, the solvers, the iteration limit and the
// right file's name beside --out (or the mechanism); the design spec is each command's.
AxleOptimizeSpec SpecOf(const std::string& mechanism, const std::vector<std::string>& solvers,
                        const AxlePointOptions& points, const FitOptions& fit,
                        const std::vector<std::string>& ignored, const std::string& needs) {
  if (!ignored.empty()) {
    throw UsageError(ignored.front() + " does not apply to an axle's " + needs);
  }
  AxleOptimizeSpec spec{
      .max_iterations = fit.max_iterations,
      .free_sides = points.sides == "free",
      .right_file =
          std::filesystem::path(TaggedPath(fit.out.empty() ? mechanism : fit.out, "right"))
              .filename()
              .string()};
  if (!solvers.empty()) spec.solvers = solvers;
  return spec;
}

// Solves, prints and writes: the command's common end. `inputs` are the files read (for the
// outputs' collision check); returns the exit code.
int Run(const std::string& command, const std::string& mechanism, const AxleOptimizeSpec& spec,
        const FitOptions& fit, std::vector<std::string> inputs) {
  std::vector<std::string> outputs;
  for (const std::string& path : {fit.out, fit.report}) {
    if (!path.empty()) outputs.push_back(path);
  }
  AxleDesign design = LoadAxleDesign(mechanism);
  const bool explicit_right = !design.mirrored() || spec.free_sides;
  if (!fit.out.empty() && explicit_right) outputs.push_back(TaggedPath(fit.out, "right"));
  for (const std::string& file : AxleFiles(mechanism, design)) inputs.push_back(file);
  CheckOutputPaths(inputs, outputs);
  AxleOptimizeResult result;
  try {
    result = OptimizeAxle(std::move(design), spec);
  } catch (const InputError& e) {
    throw InputError(mechanism + ": " + e.what(), e.key());
  }
  if (!fit.quiet) {
    for (const SolverSummary& run : result.runs) {
      std::cerr << "suspopt " << command << ": " << run.BriefReport() << "\n";
    }
  }
  if (result.result) {
    const std::string comment = "by suspopt " + command + " with " + result.best_run().solver;
    OutputBatch batch;
    if (!fit.out.empty()) {
      AxleDesign written = *result.result;
      if (explicit_right) {
        // The right file beside the written left one, under the name its block gives.
        written.left.axle->right_file = spec.right_file;
        batch.Write(TaggedPath(fit.out, "right"), MechanismFileText(*written.right, comment));
      }
      batch.Write(fit.out, MechanismFileText(written.left, comment));
    }
    if (!fit.report.empty()) batch.Write(fit.report, ToJson(result).dump(2) + "\n");
    batch.Commit();
    if (!fit.quiet) std::cout << AxleOptimizeTable(result);
  }
  if (result.status == AxleOptimizeStatus::kConverged) return kSuccess;
  std::cerr << "suspopt " << command << ": " << AxleFailureLine(result, mechanism) << "\n";
  return kSolverFailure;
}

}  // namespace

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

int RunAxleOptimize(const std::string& mechanism, const std::vector<std::string>& solvers,
                    const AxleOptimizeOptions& options, const FitOptions& fit,
                    const std::vector<std::string>& ignored) {
  AxleOptimizeSpec spec =
      SpecOf(mechanism, solvers, options.points, fit, ignored, "optimisation (--target)");
  spec.design = AxleDesignSpecOf(options);
  return Run("optimize", mechanism, spec, fit, {});
}

int RunAxleIdentify(const std::string& mechanism, const std::vector<std::string>& curves,
                    const std::vector<std::string>& solvers, const AxlePointOptions& points,
                    const FitOptions& fit, const std::vector<std::string>& ignored) {
  AxleOptimizeSpec spec =
      SpecOf(mechanism, solvers, points, fit, ignored, "identification (axle curves)");
  ApplyPoints(points, &spec.design);
  if (points.vary.empty()) spec.design.groups = {AxlePointGroup::kJoints};
  spec.estimate = true;
  for (const std::string& path : curves) {
    spec.design.measured.push_back(MeasuredCurvesOf(ReadCsvTable(path)));
    const int index = static_cast<int>(spec.design.measured.size()) - 1;
    std::vector<AxleTarget> targets = MeasuredTargets(spec.design.measured.back(), index);
    if (targets.empty()) {
      throw InputError(path +
                       ": no curve to fit: no column besides travel_mm_left, "
                       "travel_mm_right and rack_mm");
    }
    for (AxleTarget& target : targets) spec.design.targets.push_back(std::move(target));
  }
  return Run("identify", mechanism, spec, fit, curves);
}

}  // namespace suspopt::cli
