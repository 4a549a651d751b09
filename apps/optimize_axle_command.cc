#include "apps/optimize_axle_command.h"

#include <filesystem>
#include <iostream>
#include <nlohmann/json.hpp>

#include "apps/exit_codes.h"
#include "apps/option_checks.h"
#include "apps/travel_option.h"
#include "core/common/error.h"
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

}  // namespace

void AddAxleOptimizeOptions(CLI::App* cmd, AxleOptimizeOptions* options) {
  AddListOption(cmd, "--target", &options->targets,
                "An axle file's targets (docs/axles.md \"Optimising an axle\"): "
                "SWEEP:COLUMN=AIM[/TOLERANCE], SWEEP bump, roll or steer, COLUMN any of the axle "
                "table's, AIM a number, design (no change), initial (hold) or NUMBER*COLUMN");
  AddListOption(cmd, "--vary", &options->vary,
                "Axle: the points that move (default all): joints, rockers, dampers, bars",
                GroupNames());
  cmd->add_option("--sides", options->sides,
                  "Axle: mirrored (the right corner stays the left's mirror) or free")
      ->check(CLI::IsMember({"mirrored", "free"}))
      ->capture_default_str();
  cmd->add_option("--half-width", options->half_width_mm,
                  "Axle: the envelope of every point without the file's, ± mm")
      ->check(FiniteNumber(0.0, 500.0))
      ->capture_default_str();
  cmd->add_option("--bump", options->bump, "Axle: the bump sweep's travel, FROM:TO:STEP mm")
      ->check(TravelValue());
  cmd->add_option("--roll", options->roll,
                  "Axle: the roll sweep's left travel (the right's is opposite), FROM:TO:STEP mm")
      ->check(TravelValue());
  cmd->add_option("--steer", options->steer, "Axle: the steer sweep's rack, FROM:TO:STEP mm")
      ->check(TravelValue());
}

int RunAxleOptimize(const std::string& mechanism, const std::vector<std::string>& solvers,
                    const AxleOptimizeOptions& options, const FitOptions& fit,
                    const std::vector<std::string>& ignored) {
  if (!ignored.empty()) {
    throw UsageError(ignored.front() + " does not apply to an axle's optimisation (--target)");
  }
  AxleOptimizeSpec spec{
      .max_iterations = fit.max_iterations,
      .free_sides = options.sides == "free",
      .right_file =
          std::filesystem::path(TaggedPath(fit.out.empty() ? mechanism : fit.out, "right"))
              .filename()
              .string()};
  if (!solvers.empty()) spec.solvers = solvers;
  for (const std::string& item : options.targets)
    spec.design.targets.push_back(ParseAxleTarget(item));
  if (!options.vary.empty()) {
    spec.design.groups.clear();
    for (const std::string& name : options.vary) {
      spec.design.groups.push_back(*AxlePointGroupNamed(name));
    }
  }
  spec.design.half_width_mm = options.half_width_mm;
  if (!options.bump.empty()) spec.design.ranges.bump = ParseTravelOption(options.bump);
  if (!options.roll.empty()) spec.design.ranges.roll = ParseTravelOption(options.roll);
  if (!options.steer.empty()) spec.design.ranges.steer = ParseTravelOption(options.steer);

  std::vector<std::string> outputs;
  const bool free_sides = spec.free_sides;
  for (const std::string& path : {fit.out, fit.report}) {
    if (!path.empty()) outputs.push_back(path);
  }
  if (!fit.out.empty() && free_sides) outputs.push_back(TaggedPath(fit.out, "right"));
  CheckOutputPaths({mechanism}, outputs);

  AxleDesign design = LoadAxleDesign(mechanism);
  const bool explicit_right = !design.mirrored() || free_sides;
  AxleOptimizeResult result;
  try {
    result = OptimizeAxle(std::move(design), spec);
  } catch (const InputError& e) {
    throw InputError(mechanism + ": " + e.what(), e.key());
  }
  if (!fit.quiet) {
    for (const SolverSummary& run : result.runs) {
      std::cerr << "suspopt optimize: " << run.BriefReport() << "\n";
    }
  }
  if (result.result) {
    const std::string comment = "optimized by suspopt optimize with " + result.best_run().solver;
    if (!fit.out.empty()) {
      AxleDesign written = *result.result;
      if (explicit_right) {
        // The right file beside the written left one, under the name its block gives.
        written.left.axle->right_file = spec.right_file;
        WriteOutputFile(TaggedPath(fit.out, "right"), MechanismFileText(*written.right, comment));
      }
      WriteOutputFile(fit.out, MechanismFileText(written.left, comment));
    }
    if (!fit.report.empty()) WriteOutputFile(fit.report, ToJson(result).dump(2) + "\n");
    if (!fit.quiet) std::cout << AxleOptimizeTable(result);
  }
  if (result.status == AxleOptimizeStatus::kConverged) return kSuccess;
  std::cerr << "suspopt optimize: " << AxleFailureLine(result, mechanism) << "\n";
  return kSolverFailure;
}

}  // namespace suspopt::cli
