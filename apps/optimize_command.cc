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
#include "apps/optimize_axle_command.h"
#include "apps/optimize_outputs.h"
#include "apps/option_checks.h"
#include "apps/target_options.h"
#include "core/common/error.h"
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
  AxleOptimizeOptions axle;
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
                          .on_run = lines.OnRun(),
                          .isolate_ipopt = true};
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

// `optimize AXLE --target ...`: the axle's run, refusing the corner's options.
int RunOptimizeCommand(const CLI::App& cmd, const OptimizeOptions& options) {
  if (options.axle.targets.empty()) {
    const std::vector<std::string> axle_only = GivenOptions(cmd, kAxleOptimizeOptionNames);
    if (!axle_only.empty()) {
      throw UsageError(axle_only.front() + " is an axle's option: it needs --target");
    }
    return RunOptimize(options);
  }
  const std::vector<std::string> ignored =
      GivenOptions(cmd, {"--targets", "--gradient", "--free", "--reference", "--loss",
                         "--loss-scale", "--starts", "--seed", "--plot", "--min-joint-distance",
                         "--link-length", "--max-variation"});
  return RunAxleOptimize(options.mechanism,
                         cmd.count("--solver") > 0 ? options.solvers : std::vector<std::string>{},
                         options.axle, options.fit, ignored);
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
  AddAxleOptimizeOptions(cmd, &options->axle);
  cmd->callback([options, run, cmd] {
    *run = [options, cmd] { return RunOptimizeCommand(*cmd, *options); };
  });
}

}  // namespace suspopt::cli
