#include "apps/optimize_command.h"

#include <cstdint>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "apps/constraint_options.h"
#include "apps/exit_codes.h"
#include "apps/fit_options.h"
#include "apps/optimize_outputs.h"
#include "apps/option_checks.h"
#include "apps/target_options.h"
#include "core/common/names.h"
#include "core/io/csv_table.h"
#include "core/io/mechanism_file.h"
#include "solvers/solver_registry.h"
#include "usecases/optimize.h"

namespace suspopt::cli {
namespace {

struct OptimizeOptions {
  std::string mechanism;
  std::vector<std::string> solvers = {"ceres", "ipopt", "nlopt-slsqp"};
  TargetOptions targets;
  FitOptions fit;
  ConstraintOptions constraints;
};

int RunOptimize(const OptimizeOptions& options) {
  const FitOptions& fit = options.fit;
  const OptimizeOutputs outputs = fit.Outputs();
  std::vector<std::string> inputs = {options.mechanism};
  for (const std::string& path : {options.targets.curves_csv, fit.reference}) {
    if (!path.empty()) inputs.push_back(path);
  }
  CheckOutputPaths(inputs, outputs.Paths());
  const Mechanism mechanism = LoadMechanism(options.mechanism);
  SolveLines lines("optimize", fit.quiet);
  const OptimizeSpec spec{.solvers = options.solvers,
                          .max_iterations = fit.max_iterations,
                          .targets = ParseTargetOptions(options.targets),
                          .mechanism_path = options.mechanism,
                          .loss = fit.Loss(),
                          .min_joint_distance_mm = options.constraints.min_joint_distance,
                          .link_length_mm = LinkLengthLimits(options.constraints),
                          .max_variation = MaxVariationBounds(options.constraints),
                          .random_starts = fit.starts,
                          .seed = fit.seed,
                          .reference = fit.ReferenceCurves(mechanism),
                          .on_solve = lines.OnSolve(),
                          .on_run = lines.OnRun()};
  const OptimizeResult result = Optimize(mechanism, spec);
  lines.ReportStarts(fit.starts, result.random_starts_found);
  if (result.status != OptimizeStatus::kNoDesign) {
    outputs.Write(result, ToJson(result, spec),
                  "optimized by suspopt optimize with " + result.best_run().solver);
    if (!fit.quiet) std::cout << OptimizeTable(result, spec);
  }
  if (result.status == OptimizeStatus::kConverged) return kSuccess;
  std::cerr << "suspopt optimize: " << FailureLine(result, spec) << "\n";
  return kSolverFailure;
}

}  // namespace

void AddOptimizeCommand(CLI::App& app, std::function<int()>* run) {
  auto options = std::make_shared<OptimizeOptions>();
  CLI::App* cmd = app.add_subcommand(
      "optimize",
      "Whole-mechanism optimisation: all chassis joints at once, inside their envelopes, towards "
      "the scaled targets of the synthesis block or given curves (weighted by 1 mm and 0.1 deg)");
  cmd->add_option("mechanism", options->mechanism, "Mechanism file (YAML) with a synthesis block")
      ->required();
  AddListOption(cmd, "--solver", &options->solvers,
                "Solvers, comma-separated, each from every start (the best result is kept): " +
                    SolverRegistry::Global().NameList(SolverUse::kWholeMechanism) +
                    " (NLopt's --max-iterations counts evaluations)",
                WholeMechanismSolverNames());
  AddTargetOptions(cmd, &options->targets);
  AddFitOptions(cmd, &options->fit, "optimized");
  AddConstraintOptions(cmd, &options->constraints);
  cmd->callback([options, run] { *run = [options] { return RunOptimize(*options); }; });
}

}  // namespace suspopt::cli
