#include "apps/pareto_command.h"

#include <unistd.h>

#include <algorithm>
#include <cstdint>
#include <functional>
#include <iostream>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "apps/exit_codes.h"
#include "apps/optimize_axle_command.h"
#include "apps/option_checks.h"
#include "apps/pareto_outputs.h"
#include "apps/target_options.h"
#include "core/common/error.h"
#include "core/common/input_limits.h"
#include "core/common/names.h"
#include "core/io/mechanism_file.h"
#include "core/io/output_file.h"
#include "usecases/axle_pareto_study.h"
#include "usecases/pareto_study.h"

namespace suspopt::cli {
namespace {

struct ParetoCommandOptions {
  std::string mechanism;
  std::string out;
  std::vector<std::string> objectives;  // criterion names; empty: every target's
  std::string measure = "rms";
  TargetOptions targets;
  int population = 64;
  int generations = 100;
  std::uint64_t seed = 1;
  int threads = 0;  // 0: the machine's cores
  std::string polish = "ceres";
  int polish_iterations = 200;
  std::vector<double> reference;  // the hypervolume's reference point; empty: the initial design's
  std::vector<int> exports;       // designs (front.csv's `design`) to write as mechanism files
  bool quiet = false;
  AxleOptimizeOptions axle;
};

// The generation counter on a terminal's stderr (nothing under --quiet or into a file).
std::function<void(int, int)> GenerationProgress(bool quiet) {
  if (quiet || isatty(STDERR_FILENO) != 1) return nullptr;
  return [](int generation, int generations) {
    std::cerr << "\r\033[Ksuspopt pareto: generation " << generation << " of " << generations
              << std::flush;
  };
}

int Threads(int asked) {
  return asked > 0 ? asked : std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
}

// `pareto AXLE --target A,B,...`: each target an objective.
int RunAxlePareto(const ParetoCommandOptions& options, const std::vector<std::string>& ignored) {
  if (!ignored.empty()) {
    throw UsageError(ignored.front() + " does not apply to an axle's front (--target)");
  }
  AxleParetoSpec spec{.free_sides = options.axle.points.sides == "free",
                      .population = options.population,
                      .generations = options.generations,
                      .seed = options.seed,
                      .threads = Threads(options.threads),
                      .polish = options.polish,
                      .polish_iterations = options.polish_iterations,
                      .reference = options.reference};
  spec.design = AxleDesignSpecOf(options.axle);
  CheckAxleParetoSpec(spec);
  AxleDesign design = LoadAxleDesign(options.mechanism);
  const ParetoOutputs outputs(options.out, options.exports, !design.mirrored() || spec.free_sides);
  CheckOutputPaths(AxleFiles(options.mechanism, design), outputs.Paths());
  outputs.CheckDirectory();
  spec.progress = GenerationProgress(options.quiet);
  const bool progress = spec.progress != nullptr;
  AxleParetoReport report;
  try {
    report = AxleParetoFront(std::move(design), spec);
  } catch (const InputError& e) {
    throw InputError(options.mechanism + ": " + e.what(), e.key());
  }
  if (progress) std::cerr << "\r\033[K" << std::flush;
  if (report.search.front.empty()) {
    std::cerr << "suspopt pareto: " << options.mechanism
              << ": no design found that reaches every position of the sweeps\n";
    return kSolverFailure;
  }
  const std::vector<std::string> written = outputs.Write(report);
  if (options.quiet) return kSuccess;
  std::cout << AxleParetoTable(report) << "  wrote";
  for (const std::string& p : written) std::cout << " " << p;
  std::cout << "\n";
  return kSuccess;
}

int RunPareto(const ParetoCommandOptions& options) {
  const ParetoOutputs outputs(options.out, options.exports);
  std::vector<std::string> inputs = {options.mechanism};
  if (!options.targets.curves_csv.empty()) inputs.push_back(options.targets.curves_csv);
  CheckOutputPaths(inputs, outputs.Paths());
  const TargetRequest request = ParseTargetOptions(options.targets);
  CheckParetoObjectives(options.objectives);  // a misspelt one before any file is read
  const ParetoStudySpec spec{
      .targets = request,
      .mechanism_path = options.mechanism,
      .objectives = options.objectives,
      .measure = options.measure == "max" ? DeviationMeasure::kMax : DeviationMeasure::kRms,
      .population = options.population,
      .generations = options.generations,
      .seed = options.seed,
      .threads = Threads(options.threads),
      .polish = options.polish,
      .polish_iterations = options.polish_iterations,
      .reference = options.reference,
      .progress = GenerationProgress(options.quiet)};
  const bool progress = spec.progress != nullptr;
  const ParetoStudy study(LoadMechanism(options.mechanism), spec);
  outputs.CheckDirectory();
  const ParetoReport report = study.Run();
  if (progress) std::cerr << "\r\033[K" << std::flush;
  if (report.search.front.empty()) {
    std::cerr << "suspopt pareto: " << options.mechanism
              << ": no design found that assembles over the travel\n";
    return kSolverFailure;
  }
  const std::vector<std::string> written = outputs.Write(report, spec);
  if (options.quiet) return kSuccess;
  std::cout << ParetoTable(report, spec) << "  wrote";
  for (const std::string& p : written) std::cout << " " << p;
  std::cout << "\n";
  return kSuccess;
}

}  // namespace

void AddParetoCommand(CLI::App& app, std::function<int()>* run) {
  auto options = std::make_shared<ParetoCommandOptions>();
  CLI::App* cmd = app.add_subcommand(
      "pareto",
      "Pareto front of the whole mechanism's criteria inside the envelopes: NSGA-II (pagmo), "
      "each front design polished by a gradient-based solve; writes front.csv, pareto.json and "
      "a scatter matrix (front.svg, front.png)");
  cmd->add_option("mechanism", options->mechanism, "Mechanism file (YAML)")->required();
  cmd->add_option("--out", options->out, "Output directory (created when missing)")->required();
  AddListOption(cmd, "--objectives", &options->objectives,
                "Criteria, comma-separated, each an objective (default: every target's): " +
                    CriterionNameList());
  cmd->add_option("--measure", options->measure,
                  "Objective per criterion: rms (RMS deviation from the target over the travel, "
                  "in tolerances: 1 mm, 0.1 deg) or max (largest |deviation|, mm or deg)")
      ->check(CLI::IsMember({"rms", "max"}))
      ->capture_default_str();
  AddTargetOptions(cmd, &options->targets);
  cmd->add_option("--population", options->population, "NSGA-II population, a multiple of 4 from 8")
      ->check(CLI::Range(8, 100000))
      ->capture_default_str();
  cmd->add_option("--generations", options->generations, "NSGA-II generations")
      ->check(CLI::Range(0, 1000000))
      ->capture_default_str();
  cmd->add_option("--seed", options->seed, "Seed of NSGA-II (the same seed gives the same front)")
      ->check(CLI::Range(std::uint64_t{0}, std::uint64_t{4294967295u}))
      ->capture_default_str();
  cmd->add_option("--threads", options->threads,
                  "Threads for the evaluations and the polish (0: one per core)")
      ->check(CLI::Range(0, 1024))
      ->capture_default_str();
  cmd->add_option("--polish", options->polish,
                  "Solver of the polish and the single-criterion anchors (which nlopt-slsqp "
                  "follows with an epsilon-constraint solve for the other criteria): ceres, "
                  "nlopt-slsqp, or none (the NSGA-II front alone)")
      ->check(CLI::IsMember({"ceres", "nlopt-slsqp", "none"}))
      ->capture_default_str();
  cmd->add_option("--polish-iterations", options->polish_iterations,
                  "Iteration limit of each polish solve")
      ->check(CLI::Range(1, suspopt::limits::kMaxFitIterations))
      ->capture_default_str();
  cmd->add_option("--reference", options->reference,
                  "Reference point of the hypervolume, one value per objective, comma-separated "
                  "(default: the initial design's objectives)")
      ->delimiter(',')
      ->check(FiniteNumber(0.0, kMaxParetoReference));
  cmd->add_option("--export", options->exports,
                  "Write design K of front.csv as DIR/design_K.yaml (comma-separated for several)")
      ->delimiter(',')
      ->check(CLI::Range(0, 1000000));
  cmd->add_flag("--quiet", options->quiet, "Print nothing but errors");
  AddAxleOptimizeOptions(cmd, &options->axle);
  cmd->callback([options, run, cmd] {
    if (options->population % 4 != 0) {
      throw CLI::ValidationError(
          "--population", "must be a multiple of 4, got " + std::to_string(options->population));
    }
    *run = [options, cmd] {
      if (!options->axle.targets.empty()) {
        return RunAxlePareto(*options, GivenOptions(*cmd, {"--objectives", "--measure", "--targets",
                                                           "--gradient", "--free"}));
      }
      if (const auto axle_only = GivenOptions(*cmd, kAxleOptimizeOptionNames); !axle_only.empty()) {
        throw UsageError(axle_only.front() + " is an axle's option: it needs --target");
      }
      return RunPareto(*options);
    };
  });
}

}  // namespace suspopt::cli
