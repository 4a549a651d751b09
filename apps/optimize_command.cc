#include "apps/optimize_command.h"

#include <cstdint>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "apps/constraint_options.h"
#include "apps/exit_codes.h"
#include "apps/optimize_outputs.h"
#include "apps/option_checks.h"
#include "apps/progress_line.h"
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
  std::string out;
  std::string report;
  TargetOptions targets;
  std::string reference;  // curves the result is also compared with (a study's true ones)
  std::string plot;
  std::string loss = "none";
  double loss_scale = 1.0;
  int max_iterations = 1000;
  int starts = 0;  // random starts besides the design (and the per-joint result)
  ConstraintOptions constraints;
  std::uint64_t seed = 1;
  bool quiet = false;
};

int RunOptimize(const OptimizeOptions& options) {
  const OptimizeOutputs outputs{.mechanism = options.out,
                                .report = options.report,
                                .plot_stem = options.plot.empty() ? "" : PlotStem(options.plot)};
  std::vector<std::string> inputs = {options.mechanism};
  for (const std::string& path : {options.targets.curves_csv, options.reference}) {
    if (!path.empty()) inputs.push_back(path);
  }
  CheckOutputPaths(inputs, outputs.Paths());
  const Mechanism mechanism = LoadMechanism(options.mechanism);
  ProgressLine progress(!options.quiet);
  const OptimizeSpec spec{
      .solvers = options.solvers,
      .max_iterations = options.max_iterations,
      .targets = ParseTargetOptions(options.targets),
      .mechanism_path = options.mechanism,
      .loss = {ParseRobustLossKind(options.loss), options.loss_scale},
      .min_joint_distance_mm = options.constraints.min_joint_distance,
      .link_length_mm = LinkLengthLimits(options.constraints),
      .max_variation = MaxVariationBounds(options.constraints),
      .random_starts = options.starts,
      .seed = options.seed,
      .reference = options.reference.empty()
                       ? std::vector<CriterionTarget>{}
                       : TargetsFromCurves(mechanism, ReadCsvTable(options.reference)),
      .on_solve =
          [&](std::size_t k, std::size_t total, const std::string& solver,
              const std::string& start) {
            progress.Show("suspopt optimize: solve " + std::to_string(k) + " of " +
                          std::to_string(total) + ": " + solver + " from the " + start + " start");
          },
      .on_run =
          [&](const OptimizeRun& run) {
            progress.Clear();
            for (const std::string& line : RunLines(run)) {
              if (!options.quiet) std::cerr << "suspopt optimize: " << line << "\n";
            }
          }};
  const OptimizeResult result = Optimize(mechanism, spec);
  if (result.random_starts_found < options.starts && !options.quiet) {
    std::cerr << "suspopt optimize: " << options.starts - result.random_starts_found << " of "
              << options.starts
              << " random starts found no design that assembles over the travel in 100 draws\n";
  }
  if (result.status != OptimizeStatus::kNoDesign) {
    outputs.Write(result, spec);
    if (!options.quiet) std::cout << OptimizeTable(result, spec);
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
  cmd->add_option("--reference", options->reference,
                  "Also report the result's largest deviation from these curves (same format as "
                  "--targets; e.g. the noise-free curves of an identification study)");
  cmd->add_option("--loss", options->loss, "Robust loss for measured curves: none, huber, cauchy")
      ->check(CLI::IsMember(RobustLossNames()))
      ->capture_default_str();
  cmd->add_option("--loss-scale", options->loss_scale,
                  "Where the loss starts to cut, in residual units (1 = one tolerance: 1 mm, "
                  "0.1 deg)")
      ->check(FiniteNumber(1e-3, 1e3, /*min_inclusive=*/true))
      ->capture_default_str();
  cmd->add_option("--out", options->out, "Write the optimized mechanism file");
  cmd->add_option("--plot", options->plot,
                  "Draw every target criterion over the travel (initial, target, per-joint, "
                  "result) to FILE.svg and FILE.png (gnuplot)");
  cmd->add_option("--report", options->report, "Write the JSON report");
  cmd->add_option("--max-iterations", options->max_iterations, "Iteration limit per solve")
      ->check(CLI::Range(1, 100000))
      ->capture_default_str();
  AddConstraintOptions(cmd, &options->constraints);
  cmd->add_option("--starts", options->starts,
                  "Random starts inside the envelopes besides the design (each solver from each; "
                  "the best result is kept)")
      ->check(CLI::Range(0, 10000))
      ->capture_default_str();
  cmd->add_option("--seed", options->seed, "Seed of the random starts")
      ->check(CLI::Range(std::uint64_t{0}, std::uint64_t{4294967295u}))
      ->capture_default_str();
  cmd->add_flag("--quiet", options->quiet, "Print nothing but errors");
  cmd->callback([options, run] { *run = [options] { return RunOptimize(*options); }; });
}

}  // namespace suspopt::cli
