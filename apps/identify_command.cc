#include "apps/identify_command.h"

#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "apps/exit_codes.h"
#include "apps/fit_options.h"
#include "apps/option_checks.h"
#include "core/io/mechanism_file.h"
#include "solvers/solver_registry.h"
#include "usecases/identify.h"

namespace suspopt::cli {
namespace {

struct IdentifyOptions {
  std::string mechanism;
  std::string curves;
  std::vector<std::string> solvers = {"ceres"};
  FitOptions fit;
};

int RunIdentify(const IdentifyOptions& options) {
  const FitOptions& fit = options.fit;
  OptimizeOutputs outputs = fit.Outputs();
  outputs.measured = true;
  std::vector<std::string> inputs = {options.mechanism, options.curves};
  if (!fit.reference.empty()) inputs.push_back(fit.reference);
  CheckOutputPaths(inputs, outputs.Paths());
  const Mechanism mechanism = LoadMechanism(options.mechanism);
  SolveLines lines("identify", fit.quiet);
  const IdentifySpec spec{.curves_csv = options.curves,
                          .mechanism_path = options.mechanism,
                          .solvers = options.solvers,
                          .loss = fit.Loss(),
                          .max_iterations = fit.max_iterations,
                          .random_starts = fit.starts,
                          .seed = fit.seed,
                          .reference = fit.ReferenceCurves(mechanism),
                          .on_solve = lines.OnSolve(),
                          .on_run = lines.OnRun()};
  const IdentifyResult result = Identify(mechanism, spec);
  lines.ReportStarts(fit.starts, result.fit.random_starts_found);
  if (result.fit.status != OptimizeStatus::kNoDesign) {
    outputs.Write(result.fit, ToJson(result, spec),
                  "identified by suspopt identify from " + options.curves + " with " +
                      result.fit.best_run().solver);
    if (!fit.quiet) std::cout << IdentifyTable(result, spec);
  }
  if (result.fit.status == OptimizeStatus::kConverged) return kSuccess;
  std::cerr << "suspopt identify: " << FailureLine(result, spec) << "\n";
  return kSolverFailure;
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
  cmd->add_option("--curves", options->curves,
                  "The measured curves (CSV with the columns of analyze --out: travel_mm and any "
                  "of d_track_mm, d_wheelbase_mm, d_toe_deg, d_camber_deg, caster_deg, kpi_deg, "
                  "scrub_radius_mm; each one present is fitted)")
      ->required();
  AddListOption(cmd, "--solver", &options->solvers,
                "Solvers, comma-separated, each from every start (the best fit is kept): " +
                    SolverRegistry::Global().NameList(SolverUse::kWholeMechanism),
                WholeMechanismSolverNames());
  AddFitOptions(cmd, &options->fit, "identified");
  cmd->callback([options, run] { *run = [options] { return RunIdentify(*options); }; });
}

}  // namespace suspopt::cli
