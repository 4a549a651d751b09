#include "apps/identify_command.h"

#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "apps/exit_codes.h"
#include "apps/fit_options.h"
#include "apps/optimize_axle_command.h"
#include "apps/option_checks.h"
#include "core/common/error.h"
#include "core/io/csv_table.h"
#include "core/io/mechanism_file.h"
#include "solvers/solver_registry.h"
#include "usecases/identify.h"

namespace suspopt::cli {
namespace {

struct IdentifyOptions {
  std::string mechanism;
  std::vector<std::string> curves;
  std::vector<std::string> solvers = {"ceres"};
  FitOptions fit;
  AxlePointOptions axle;
};

int RunIdentify(const IdentifyOptions& options) {
  if (options.curves.size() != 1) {
    throw UsageError("--curves: a corner's identification fits one file of curves");
  }
  const FitOptions& fit = options.fit;
  OptimizeOutputs outputs = fit.Outputs();
  outputs.measured = true;
  std::vector<std::string> inputs = {options.mechanism, options.curves.front()};
  if (!fit.reference.empty()) inputs.push_back(fit.reference);
  CheckOutputPaths(inputs, outputs.Paths());
  const Mechanism mechanism = LoadMechanism(options.mechanism);
  SolveLines lines("identify", fit.quiet);
  const IdentifySpec spec{.curves_csv = options.curves.front(),
                          .mechanism_path = options.mechanism,
                          .solvers = options.solvers,
                          .loss = fit.Loss(),
                          .max_iterations = fit.max_iterations,
                          .random_starts = fit.starts,
                          .seed = fit.seed,
                          .reference = fit.ReferenceCurves(mechanism),
                          .on_solve = lines.OnSolve(),
                          .on_run = lines.OnRun(),
                          .isolate_ipopt = true};
  const IdentifyResult result = Identify(mechanism, spec);
  lines.ReportStarts(fit.starts, result.fit.random_starts_found);
  if (result.fit.status != OptimizeStatus::kNoDesign) {
    outputs.Write(result.fit, ToJson(result, spec),
                  "identified by suspopt identify from " + options.curves.front() + " with " +
                      result.fit.best_run().solver);
    if (!fit.quiet) std::cout << IdentifyTable(result, spec);
  }
  if (result.fit.status == OptimizeStatus::kConverged) return kSuccess;
  std::cerr << "suspopt identify: " << FailureLine(result, spec) << "\n";
  return kSolverFailure;
}

// An axle's curves (their rows name travel_mm_left) go to the axle's identification; the
// corner's options are refused there, the axle's without them.
int RunIdentifyCommand(const CLI::App& cmd, const IdentifyOptions& options) {
  const bool axle = ReadCsvTable(options.curves.front()).Find("travel_mm_left") != nullptr;
  if (!axle) {
    const std::vector<std::string> axle_only = GivenOptions(cmd, kAxlePointOptionNames);
    if (!axle_only.empty()) {
      throw UsageError(axle_only.front() +
                       " is an axle's option: its curves are an axle's table "
                       "(travel_mm_left, ...)");
    }
    return RunIdentify(options);
  }
  return RunAxleIdentify(
      options.mechanism, options.curves,
      cmd.count("--solver") > 0 ? options.solvers : std::vector<std::string>{}, options.axle,
      options.fit,
      GivenOptions(cmd, {"--reference", "--loss", "--loss-scale", "--starts", "--seed", "--plot"}));
}

}  // namespace

void AddIdentifyCommand(CLI::App& app, std::function<int()>* run) {
  auto options = std::make_shared<IdentifyOptions>();
  CLI::App* cmd = app.add_subcommand(
      "identify",
      "Fit every chassis joint to measured curves (inside the envelopes) and report how well the "
      "curves determine each coordinate: its standard error, the rank and the weakest direction");
  cmd->add_option("mechanism", options->mechanism,
                  "Mechanism file (YAML): the starting design and its envelopes")
      ->required();
  AddListOption(cmd, "--curves", &options->curves,
                "The measured curves (CSV with the columns of analyze --out: travel_mm and any "
                "of d_track_mm, d_wheelbase_mm, d_toe_deg, d_camber_deg, caster_deg, kpi_deg, "
                "scrub_radius_mm; each one present is fitted). An axle's: one or more of its "
                "tables (travel_mm_left, travel_mm_right, rack_mm and any of its columns)")
      ->required();
  AddListOption(cmd, "--solver", &options->solvers,
                "Solvers, comma-separated, each from every start (the best fit is kept): " +
                    SolverRegistry::Global().NameList(SolverUse::kWholeMechanism),
                WholeMechanismSolverNames());
  AddFitOptions(cmd, &options->fit, "identified");
  AddAxlePointOptions(cmd, &options->axle);
  cmd->callback([options, run, cmd] {
    *run = [options, cmd] { return RunIdentifyCommand(*cmd, *options); };
  });
}

}  // namespace suspopt::cli
