#include "apps/pareto_runs.h"

#include <unistd.h>

#include <algorithm>
#include <functional>
#include <iostream>
#include <thread>

#include "apps/exit_codes.h"
#include "apps/option_checks.h"
#include "apps/pareto_outputs.h"
#include "core/common/error.h"
#include "core/io/mechanism_file.h"
#include "usecases/axle_pareto_study.h"
#include "usecases/pareto_study.h"

namespace suspopt::cli {
namespace {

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

}  // namespace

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

}  // namespace suspopt::cli
