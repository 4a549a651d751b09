#include "apps/optimize_axle_command.h"

#include <filesystem>
#include <iostream>
#include <nlohmann/json.hpp>
#include <utility>

#include "apps/exit_codes.h"
#include "apps/option_checks.h"
#include "apps/travel_option.h"
#include "core/common/error.h"
#include "core/io/csv_table.h"
#include "core/io/mechanism_file.h"
#include "core/io/output_file.h"
#include "usecases/optimize_axle.h"

namespace suspopt::cli {
namespace {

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
              .string(),
      .isolate_ipopt = true};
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
