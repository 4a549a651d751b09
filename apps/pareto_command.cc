#include "apps/pareto_command.h"

#include <unistd.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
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
#include "core/common/input_limits.h"
#include "core/common/names.h"
#include "core/io/csv.h"
#include "core/io/mechanism_file.h"
#include "core/io/output_file.h"
#include "problems/design_objectives.h"
#include "solvers/pareto_search.h"
#include "solvers/solver_registry.h"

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

std::string Number(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.10g", v);
  return buffer;
}

std::string Short(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.4g", v);
  return buffer;
}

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
  {
    std::vector<std::string> outputs = {csv_path, json_path};
    for (const std::string& p : PlotPaths(plot_stem)) outputs.push_back(p);
    for (int k : options.exports)
      outputs.push_back(options.out + "/design_" + std::to_string(k) + ".yaml");
    std::vector<std::string> inputs = {options.mechanism};
    if (!options.targets.curves_csv.empty()) inputs.push_back(options.targets.curves_csv);
    CheckOutputPaths(inputs, outputs);
  }
  const DeviationMeasure measure =
      options.measure == "max" ? DeviationMeasure::kMax : DeviationMeasure::kRms;
  const TargetRequest request = ParseTargetOptions(options.targets);
  // Objective names first: a misspelt one is a usage error before any file is read.
  std::vector<const Criterion*> chosen;
  for (const std::string& name : options.objectives) {
    const Criterion* criterion = FindCriterion(name);
    if (criterion == nullptr) {
      throw UsageError("--objectives: unknown criterion " + Quoted(name) +
                       " (known: " + CriterionNameList() + ")");
    }
    chosen.push_back(criterion);
  }
  const int threads = options.threads > 0
                          ? options.threads
                          : std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
  // The polish's solver, and SLSQP for the anchors' ε-constraint steps (both in this process:
  // they run on several threads).
  std::unique_ptr<Solver> polisher, constrained_polisher;
  if (options.polish != "none") {
    polisher = MakeWholeMechanismSolver(options.polish, {options.polish_iterations, false});
    constrained_polisher =
        MakeWholeMechanismSolver("nlopt-slsqp", {options.polish_iterations, false});
  }

  std::vector<std::string> defaulted;
  const Mechanism mechanism =
      LoadMechanism(options.mechanism)
          .WithDefaultEnvelopes(limits::kDefaultEnvelopeHalfWidthMm, &defaulted);
  const DesignTargets design_targets = MakeDesignTargets(mechanism, request, options.mechanism);
  const std::vector<CriterionTarget>& all_targets = design_targets.targets;
  WholeMechanismSpec spec;
  if (chosen.empty()) {
    spec.targets = all_targets;
  } else {
    for (const Criterion* criterion : chosen) {
      const auto found = std::find_if(
          all_targets.begin(), all_targets.end(),
          [&](const CriterionTarget& t) { return t.criterion.name == criterion->name; });
      if (found == all_targets.end()) {
        std::string known;
        for (const CriterionTarget& t : all_targets) {
          known += (known.empty() ? "" : ", ") + std::string(t.criterion.name);
        }
        throw UsageError("--objectives: no target for '" + std::string(criterion->name) +
                         "' (the targets are " + known + ")");
      }
      spec.targets.push_back(*found);
    }
  }
  if (spec.targets.size() < 2) {
    throw UsageError("--objectives: a Pareto front needs at least two objectives");
  }
  if (!options.reference.empty() && options.reference.size() != spec.targets.size()) {
    throw UsageError("--reference: " + std::to_string(spec.targets.size()) +
                     " values expected (one per objective), got " +
                     std::to_string(options.reference.size()));
  }
  const DesignObjectives objectives(mechanism, spec, measure);
  const std::vector<std::string> names = objectives.names();

  ParetoOptions search;
  search.population = options.population;
  search.generations = options.generations;
  search.seed = options.seed;
  search.threads = threads;
  search.polisher = polisher.get();
  search.constrained_polisher = constrained_polisher.get();
  if (const std::string problem = ParetoOptionsProblem(objectives, search); !problem.empty()) {
    throw UsageError("--population: " + problem);
  }
  CheckWritableDirectory(options.out);
  const bool progress = !options.quiet && isatty(STDERR_FILENO) == 1;
  if (progress) {
    search.progress = [](int generation, int generations) {
      std::cerr << "\r\033[Ksuspopt pareto: generation " << generation << " of " << generations
                << std::flush;
    };
  }
  const ParetoResult result = ParetoSearch(objectives, search);
  if (progress) std::cerr << "\r\033[K" << std::flush;
  if (result.front.empty()) {
    std::cerr << "suspopt pareto: " << options.mechanism
              << ": no design found that assembles over the travel\n";
    return kSolverFailure;
  }

  // Everything is checked before the first file is written: the directory keeps the earlier
  // run's files whole when this one fails.
  for (int k : options.exports) {
    if (k < 0 || static_cast<std::size_t>(k) >= result.front.size()) {
      throw UsageError("--export " + std::to_string(k) + ": the front has designs 0 to " +
                       std::to_string(result.front.size() - 1) + "; nothing written");
    }
  }
  const bool initial_assembles = result.initial_objectives[0] < kUnassembledObjective;
  std::vector<double> reference = options.reference;
  std::string reference_kind = "given";
  std::vector<std::vector<double>> points;
  for (const ParetoDesign& d : result.front) points.push_back(d.objectives);
  if (reference.empty()) {
    if (initial_assembles) {
      reference = result.initial_objectives;
      reference_kind = "initial design";
    } else {
      // No initial design to compare with: the front's worst in each objective, plus 10 %.
      reference.assign(names.size(), 0.0);
      for (const std::vector<double>& p : points) {
        for (std::size_t k = 0; k < p.size(); ++k) reference[k] = std::max(reference[k], p[k]);
      }
      for (double& r : reference) r *= 1.1;
      reference_kind = "front's nadir + 10 %";
    }
  }
  int counted = 0;
  const double hypervolume = Hypervolume(points, reference, &counted);

  // front.csv, numbers only: design, the objectives, then every chassis joint's coordinates
  // (pareto.json says where each design comes from).
  std::ostringstream csv;
  csv << "design";
  for (const std::string& n : names) csv << "," << n;
  for (const ChassisJointInfo& j : mechanism.chassis_joints()) {
    for (const char* axis : {"x", "y", "z"}) csv << "," << j.id << "_" << axis << "_mm";
  }
  csv << "\n";
  nlohmann::json front_json = nlohmann::json::array();
  for (std::size_t d = 0; d < result.front.size(); ++d) {
    const ParetoDesign& design = result.front[d];
    csv << d;
    nlohmann::json row = {{"design", d}, {"origin", std::string(ToString(design.origin))}};
    for (std::size_t k = 0; k < names.size(); ++k) {
      csv << "," << Number(design.objectives[k]);
      row[names[k]] = design.objectives[k];
    }
    for (const Vec3& p : objectives.Joints(design.parameters.data())) {
      csv << "," << Number(p.x()) << "," << Number(p.y()) << "," << Number(p.z());
    }
    csv << "\n";
    front_json.push_back(row);
  }
  WriteOutputFile(csv_path, csv.str());
  std::vector<std::string> written = {csv_path};
  for (int k : options.exports) {
    const ParetoDesign& design = result.front[static_cast<std::size_t>(k)];
    std::ostringstream file;
    WriteMechanismFile(WithChassisJoints(mechanism, objectives.Joints(design.parameters.data())),
                       file,
                       "design " + std::to_string(k) + " of the Pareto front of suspopt pareto");
    const std::string path = options.out + "/design_" + std::to_string(k) + ".yaml";
    WriteOutputFile(path, file.str());
    written.push_back(path);
  }
  // Each objective's unit, and the plot's axes: the objectives with their units.
  std::vector<std::string> units, axes;
  for (std::size_t k = 0; k < names.size(); ++k) {
    const Criterion& criterion = spec.targets[k].criterion;
    char unit[64];
    if (measure == DeviationMeasure::kRms) {
      std::snprintf(unit, sizeof unit, "tolerances of %g %s", criterion.tolerance,
                    std::string(criterion.unit).c_str());
    } else {
      std::snprintf(unit, sizeof unit, "%s", std::string(criterion.unit).c_str());
    }
    units.push_back(unit);
    axes.push_back(names[k] + " [" + unit + "]");
  }
  PlotFront(mechanism.name() + ": Pareto front", axes, points,
            initial_assembles ? std::optional(result.initial_objectives) : std::nullopt, plot_stem);
  written.push_back(plot_stem + ".svg");

  const double rate = result.evaluation_seconds > 0.0
                          ? static_cast<double>(result.evaluations) / result.evaluation_seconds
                          : 0.0;
  nlohmann::json best = nlohmann::json::object();
  std::ostringstream table;
  table << mechanism.name() << ": Pareto front of " << names.size() << " objectives (NSGA-II, "
        << "population " << options.population << ", " << options.generations
        << " generations, seed " << options.seed << "; polish: " << options.polish << ")\n";
  table << "  targets: " << design_targets.source;
  if (!design_targets.held.empty()) {
    std::string held;
    for (const std::string& name : design_targets.held) held += (held.empty() ? "" : ", ") + name;
    table << "; held at their initial curves: " << held;
  }
  table << "\n  envelopes: " << EnvelopeSource(mechanism, defaulted) << "\n";
  table << "  designs on the front: " << result.front.size() << " (" << result.front_from_polish
        << " from the polish)\n";
  table << "  evaluations: " << result.evaluations << " in " << Short(result.evaluation_seconds)
        << " s on " << threads << " thread" << (threads == 1 ? "" : "s") << " (" << Short(rate)
        << " per second), " << result.unassembled_evaluations << " did not assemble\n";
  if (polisher) {
    table << "  polish: " << result.polish_solves << " solves, " << result.polish_calls
          << " problem calls in " << Short(result.polish_seconds) << " s\n";
  }
  table << "  hypervolume: " << Short(hypervolume) << " against (";
  for (std::size_t k = 0; k < reference.size(); ++k)
    table << (k ? ", " : "") << Short(reference[k]);
  table << ") (" << reference_kind << "), " << counted << " of " << result.front.size()
        << " designs inside it\n";
  table << "  "
        << "objective" << std::string(20 - 9, ' ') << "   initial      best  design  unit\n";
  for (std::size_t k = 0; k < names.size(); ++k) {
    std::size_t arg = 0;
    for (std::size_t d = 1; d < result.front.size(); ++d) {
      if (result.front[d].objectives[k] < result.front[arg].objectives[k]) arg = d;
    }
    best[names[k]] = {{"value", result.front[arg].objectives[k]}, {"design", arg}};
    char line[160];
    std::snprintf(line, sizeof line, "  %-20s %9s %9s %7zu  %s\n", names[k].c_str(),
                  initial_assembles ? Short(result.initial_objectives[k]).c_str() : "-",
                  Short(result.front[arg].objectives[k]).c_str(), arg, units[k].c_str());
    table << line;
  }
  nlohmann::json initial_json = nlohmann::json::object();
  for (std::size_t k = 0; k < names.size(); ++k) {
    initial_json[names[k]] =
        initial_assembles ? nlohmann::json(result.initial_objectives[k]) : nlohmann::json(nullptr);
  }
  const nlohmann::json report = {
      {"mechanism", mechanism.name()},
      {"objectives", names},
      {"measure", std::string(ToString(measure))},
      {"algorithm",
       {{"name", "nsga2"},
        {"population", options.population},
        {"generations", options.generations},
        {"seed", options.seed},
        {"threads", threads}}},
      {"polish", options.polish},
      {"targets", design_targets.source},
      {"held", design_targets.held},
      {"envelopes", {{"source", EnvelopeSource(mechanism, defaulted)}, {"defaulted", defaulted}}},
      {"initial", initial_json},
      {"hypervolume",
       {{"value", hypervolume},
        {"reference", reference},
        {"reference_kind", reference_kind},
        {"designs_counted", counted}}},
      {"evaluations",
       {{"count", result.evaluations},
        {"unassembled", result.unassembled_evaluations},
        {"seconds", result.evaluation_seconds},
        {"per_second", rate}}},
      {"evolution_seconds", result.evolution_seconds},
      {"polish_record",
       {{"solves", result.polish_solves},
        {"problem_calls", result.polish_calls},
        {"seconds", result.polish_seconds},
        {"front_designs", result.front_from_polish}}},
      {"best", best},
      {"front", front_json}};
  WriteOutputFile(json_path, report.dump(1) + "\n");
  written.push_back(json_path);
  RemoveStaleDesigns(options.out, options.exports);
  table << "  wrote";
  for (const std::string& p : written) table << " " << p;
  table << "\n";
  if (!options.quiet) std::cout << table.str();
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
