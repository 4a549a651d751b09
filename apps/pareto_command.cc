#include "apps/pareto_command.h"

#include <unistd.h>

#include <algorithm>
#include <charconv>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>
#include <string>
#include <string_view>
#include <thread>
#include <vector>

#include "apps/exit_codes.h"
#include "apps/front_plot.h"
#include "apps/option_checks.h"
#include "apps/plot_files.h"
#include "apps/target_options.h"
#include "core/common/error.h"
#include "core/common/names.h"
#include "core/io/mechanism_file.h"
#include "core/io/output_file.h"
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
};

// The design_K.yaml files an earlier run left in `dir` that this run did not export: their K
// would name other designs of this run's front.
void RemoveStaleDesigns(const std::string& dir, const std::vector<int>& exports) {
  constexpr std::string_view kPrefix = "design_", kSuffix = ".yaml";
  std::error_code ec;
  for (const auto& entry : std::filesystem::directory_iterator(dir, ec)) {
    const std::string name = entry.path().filename().string();
    if (name.size() <= kPrefix.size() + kSuffix.size() || !name.starts_with(kPrefix) ||
        !name.ends_with(kSuffix)) {
      continue;
    }
    const std::string_view digits = std::string_view(name).substr(
        kPrefix.size(), name.size() - kPrefix.size() - kSuffix.size());
    int k = -1;
    const auto [end, status] = std::from_chars(digits.data(), digits.data() + digits.size(), k);
    if (status != std::errc() || end != digits.data() + digits.size() ||
        std::find(exports.begin(), exports.end(), k) != exports.end()) {
      continue;
    }
    std::filesystem::remove(entry.path(), ec);
  }
}

int RunPareto(const ParetoCommandOptions& options) {
  const std::string csv_path = options.out + "/front.csv";
  const std::string json_path = options.out + "/pareto.json";
  const std::string plot_stem = options.out + "/front";
  const auto design_path = [&](int k) {
    return options.out + "/design_" + std::to_string(k) + ".yaml";
  };
  std::vector<std::string> outputs = {csv_path, json_path};
  for (const std::string& p : PlotPaths(plot_stem)) outputs.push_back(p);
  for (int k : options.exports) outputs.push_back(design_path(k));
  std::vector<std::string> inputs = {options.mechanism};
  if (!options.targets.curves_csv.empty()) inputs.push_back(options.targets.curves_csv);
  CheckOutputPaths(inputs, outputs);
  const TargetRequest request = ParseTargetOptions(options.targets);
  CheckParetoObjectives(options.objectives);  // a misspelt one before any file is read
  const bool progress = !options.quiet && isatty(STDERR_FILENO) == 1;
  const ParetoStudySpec spec{
      .targets = request,
      .mechanism_path = options.mechanism,
      .objectives = options.objectives,
      .measure = options.measure == "max" ? DeviationMeasure::kMax : DeviationMeasure::kRms,
      .population = options.population,
      .generations = options.generations,
      .seed = options.seed,
      .threads = options.threads > 0
                     ? options.threads
                     : std::max(1, static_cast<int>(std::thread::hardware_concurrency())),
      .polish = options.polish,
      .polish_iterations = options.polish_iterations,
      .reference = options.reference,
      .progress = progress ? std::function<void(int, int)>([](int generation, int generations) {
        std::cerr << "\r\033[Ksuspopt pareto: generation " << generation << " of " << generations
                  << std::flush;
      })
                           : nullptr};
  const ParetoStudy study(LoadMechanism(options.mechanism), spec);
  CheckWritableDirectory(options.out);
  const ParetoReport report = study.Run();
  if (progress) std::cerr << "\r\033[K" << std::flush;
  const std::vector<ParetoDesign>& front = report.search.front;
  if (front.empty()) {
    std::cerr << "suspopt pareto: " << options.mechanism
              << ": no design found that assembles over the travel\n";
    return kSolverFailure;
  }
  // Everything is checked before the first file is written: the directory keeps the earlier
  // run's files whole when this one fails.
  for (int k : options.exports) {
    if (k < 0 || static_cast<std::size_t>(k) >= front.size()) {
      throw UsageError("--export " + std::to_string(k) + ": the front has designs 0 to " +
                       std::to_string(front.size() - 1) + "; nothing written");
    }
  }
  WriteOutputFile(csv_path, FrontCsv(report));
  std::vector<std::string> written = {csv_path};
  for (int k : options.exports) {
    std::ostringstream file;
    WriteMechanismFile(report.designs[static_cast<std::size_t>(k)], file,
                       "design " + std::to_string(k) + " of the Pareto front of suspopt pareto");
    WriteOutputFile(design_path(k), file.str());
    written.push_back(design_path(k));
  }
  std::vector<std::string> axes;  // the objectives with their units
  std::vector<std::vector<double>> points;
  for (std::size_t k = 0; k < report.names.size(); ++k) {
    axes.push_back(report.names[k] + " [" + report.units[k] + "]");
  }
  for (const ParetoDesign& d : front) points.push_back(d.objectives);
  PlotFront(
      report.mechanism + ": Pareto front", axes, points,
      report.initial_assembles ? std::optional(report.search.initial_objectives) : std::nullopt,
      plot_stem);
  written.push_back(plot_stem + ".svg");
  WriteOutputFile(json_path, ToJson(report, spec).dump(1) + "\n");
  written.push_back(json_path);
  RemoveStaleDesigns(options.out, options.exports);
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
      ->check(CLI::Range(1, 100000))
      ->capture_default_str();
  cmd->add_option("--reference", options->reference,
                  "Reference point of the hypervolume, one value per objective, comma-separated "
                  "(default: the initial design's objectives)")
      ->delimiter(',')
      ->check(FiniteNumber(0.0, 1e11));
  cmd->add_option("--export", options->exports,
                  "Write design K of front.csv as DIR/design_K.yaml (comma-separated for several)")
      ->delimiter(',')
      ->check(CLI::Range(0, 1000000));
  cmd->add_flag("--quiet", options->quiet, "Print nothing but errors");
  cmd->callback([options, run] {
    if (options->population % 4 != 0) {
      throw CLI::ValidationError(
          "--population", "must be a multiple of 4, got " + std::to_string(options->population));
    }
    *run = [options] { return RunPareto(*options); };
  });
}

}  // namespace suspopt::cli
