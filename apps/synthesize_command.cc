#include "apps/synthesize_command.h"

#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "apps/criteria_plot.h"
#include "apps/exit_codes.h"
#include "apps/option_checks.h"
#include "apps/plot_files.h"
#include "core/common/error.h"
#include "core/common/names.h"
#include "core/io/mechanism_file.h"
#include "core/io/output_file.h"
#include "problems/mechanism_synthesis.h"
#include "solvers/solver_registry.h"

namespace suspopt::cli {
namespace {

struct SynthesizeOptions {
  std::string mechanism;
  std::vector<std::string> solvers = {"lls"};
  std::string out;
  std::string report;
  std::string plot;
  std::vector<double> scale;
  bool unguarded = false;
  double max_move_mm = 200.0;
  int max_iterations = 0;
  bool in_process = false;
  bool quiet = false;
};

// RESULT.yaml → RESULT.<solver>.yaml when several solvers write.
std::string PathFor(const std::string& path, const std::string& solver, bool several) {
  return path.empty() || !several ? path : TaggedPath(path, solver);
}

int RunSynthesize(const SynthesizeOptions& options) {
  const bool several = options.solvers.size() > 1;
  {
    std::vector<std::string> outputs;
    for (const std::string& name : options.solvers) {
      for (const std::string& path : {options.out, options.report}) {
        if (!path.empty()) outputs.push_back(PathFor(path, name, several));
      }
    }
    if (!options.plot.empty()) {
      for (const std::string& path : PlotPaths(PlotStem(options.plot))) {
        outputs.push_back(path);
      }
    }
    CheckOutputPaths({options.mechanism}, outputs);
  }
  const Mechanism mechanism = LoadMechanism(options.mechanism);
  SynthesisOptions synthesis;
  synthesis.guarded = !options.unguarded;
  synthesis.max_move_mm = options.max_move_mm;
  if (!options.scale.empty()) {
    if (options.scale.size() != 4) {
      throw UsageError("--scale needs four numbers: track,wheelbase,camber,toe");
    }
    synthesis.scale = WithPaperScales(
        mechanism, {options.scale[0], options.scale[1], options.scale[2], options.scale[3]});
  }
  std::vector<SynthesisResult> results;
  int exit_code = kSuccess;
  for (const std::string& name : options.solvers) {
    const std::unique_ptr<Solver> solver =
        MakeSolver(name, {options.max_iterations, !options.in_process});
    SynthesisResult result = Synthesize(mechanism, *solver, synthesis);
    if (const std::string path = PathFor(options.out, name, several); !path.empty()) {
      std::ostringstream out;
      WriteMechanismFile(
          result.synthesized, out,
          mechanism.name() + " synthesized by suspopt with " + name + " (" + result.status + ")");
      WriteOutputFile(path, out.str());
    }
    if (const std::string path = PathFor(options.report, name, several); !path.empty()) {
      // Solver messages are not ours: what is not UTF-8 is replaced rather than failing late.
      WriteOutputFile(
          path,
          ToJson(result).dump(1, ' ', false, nlohmann::json::error_handler_t::replace) + "\n");
    }
    if (!options.quiet) {
      WriteSynthesisTable(result, std::cout);
      std::cout << "\n";
    }
    if (!result.ok()) {
      std::cerr << "suspopt synthesize: " << options.mechanism << ": " << name << ": "
                << result.status << ": " << Printable(result.message, 300) << "\n";
      exit_code = kSolverFailure;
    }
    results.push_back(std::move(result));
  }
  if (!options.plot.empty()) PlotCriteria(results, PlotStem(options.plot));
  return exit_code;
}

}  // namespace

void AddSynthesizeCommand(CLI::App& app, std::function<int()>* run) {
  auto options = std::make_shared<SynthesizeOptions>();
  CLI::App* cmd = app.add_subcommand(
      "synthesize",
      "Multi-criteria synthesis (paper eq. 7-22): impose scaled variations of track, wheelbase, "
      "toe and camber and fit every chassis joint");
  cmd->add_option("mechanism", options->mechanism, "Mechanism file with a synthesis block (YAML)")
      ->required();
  const std::string known = SolverRegistry::Global().NameList(SolverUse::kGeneral);
  AddListOption(cmd, "--solver", &options->solvers,
                "Solvers, comma-separated, each run in turn: lls (the paper's linearized least "
                "squares), ceres (Levenberg-Marquardt), ipopt (inside the envelopes), or any of " +
                    known,
                SolverNames());
  cmd->add_option("--out", options->out,
                  "Write the synthesized mechanism file (RESULT.SOLVER.yaml for several solvers)");
  cmd->add_option("--report", options->report,
                  "Write the JSON report (REPORT.SOLVER.json likewise)");
  cmd->add_option("--plot", options->plot,
                  "Draw the criteria over the travel to FILE.svg and FILE.png (gnuplot)");
  cmd->add_option("--scale", options->scale,
                  "Override the scale coefficients: track,wheelbase,camber,toe")
      ->delimiter(',')
      ->check(FiniteNumber(0.0, 1.0, true));
  cmd->add_flag(
      "--unguarded", options->unguarded,
      "Let every joint move in all directions, even undetermined ones (RS revolute axis)");
  cmd->add_option("--max-move", options->max_move_mm,
                  "Guarded: the largest correction of a joint along a free direction, mm")
      ->check(FiniteNumber(0.0, 1e5))
      ->capture_default_str();
  cmd->add_option("--max-iterations", options->max_iterations,
                  "Iteration limit of the iterative solvers (default: their own)")
      ->check(CLI::Range(1, 10000000));
  cmd->add_flag("--in-process", options->in_process,
                "Run Ipopt in this process (faster) instead of a child process per fit (a crash "
                "inside MUMPS is then fatal instead of a reported failure)");
  cmd->add_flag("--quiet", options->quiet, "Do not print the summary tables");
  cmd->callback([options, run] { *run = [options] { return RunSynthesize(*options); }; });
}

}  // namespace suspopt::cli
