#include "apps/optimize_command.h"

#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <limits>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "apps/curve_plot.h"
#include "apps/exit_codes.h"
#include "apps/option_checks.h"
#include "apps/plot_files.h"
#include "apps/target_options.h"
#include "core/common/error.h"
#include "core/common/input_limits.h"
#include "core/common/names.h"
#include "core/io/csv_table.h"
#include "core/io/mechanism_file.h"
#include "core/io/output_file.h"
#include "problems/mechanism_synthesis.h"
#include "problems/whole_mechanism_problem.h"
#include "solvers/solver_registry.h"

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
  double min_joint_distance = 50.0;
  std::string link_length;                 // MIN:MAX, empty: no limits
  std::vector<std::string> max_variation;  // CRITERION=EPSILON
  std::uint64_t seed = 1;
  bool quiet = false;
};

// One row of the deviation table: the RMS deviations in tolerances, "-" where there is no
// per-joint result; the largest deviations with their unit, nothing where a column does not apply
// (the total's; the reference's, without one).
std::string Row(const std::string& name, const std::string& tolerance, double initial,
                std::optional<double> per_joint, double result, const std::string& max_abs,
                const std::string& reference_max) {
  char per_joint_text[32] = "-";
  if (per_joint) std::snprintf(per_joint_text, sizeof per_joint_text, "%.4f", *per_joint);
  char line[256];
  std::snprintf(line, sizeof line, "  %-19s %9s %11.4f %11s %11.4f %13s %13s", name.c_str(),
                tolerance.c_str(), initial, per_joint_text, result, max_abs.c_str(),
                reference_max.c_str());
  std::string row = line;
  row.erase(row.find_last_not_of(' ') + 1);
  return row + "\n";
}

// A target is met when its largest deviation is a thousandth of its tolerance (1 µm, 1e-4 deg):
// a solve that stopped at its iteration limit there has done what was asked.
bool TargetsMet(const WeightedDeviation& achieved, const std::vector<CriterionTarget>& targets) {
  for (std::size_t c = 0; c < targets.size(); ++c) {
    if (!(achieved.max_abs[c] <= 1e-3 * targets[c].criterion.tolerance)) return false;
  }
  return true;
}

// `value` with the criterion's unit: "5.33e-11 mm".
std::string WithUnit(std::optional<double> value, const Criterion& criterion) {
  if (!value) return "";
  char text[48];
  std::snprintf(text, sizeof text, "%.3g %s", *value, std::string(criterion.unit).c_str());
  return text;
}

// A transient line on stderr saying which solve runs, for runs past a second (or
// SUSPOPT_PROGRESS_DELAY_S seconds) when stderr is a terminal (never in a pipe or a log).
class ProgressLine {
 public:
  explicit ProgressLine(bool enabled)
      : enabled_(enabled && isatty(STDERR_FILENO) == 1),
        started_(std::chrono::steady_clock::now()) {
    if (const char* delay = std::getenv("SUSPOPT_PROGRESS_DELAY_S")) {
      char* end = nullptr;
      const double seconds = std::strtod(delay, &end);
      if (end != delay && *end == '\0' && seconds >= 0.0 && seconds < 1e6) delay_s_ = seconds;
    }
  }
  void Show(const std::string& text) {
    if (!enabled_ ||
        std::chrono::duration<double>(std::chrono::steady_clock::now() - started_).count() <
            delay_s_) {
      return;
    }
    std::cerr << "\r\033[K" << text << std::flush;
    shown_ = true;
  }
  void Clear() {
    if (shown_) std::cerr << "\r\033[K" << std::flush;
    shown_ = false;
  }

 private:
  bool enabled_;
  double delay_s_ = 1.0;
  bool shown_ = false;
  std::chrono::steady_clock::time_point started_;
};

struct Candidate {
  std::string start;  // "design", "per-joint" or "random-K"
  WholeMechanismSolve solve;
  double violation;  // of the constraints: mm, or the criterion's unit for an ε-constraint
};

// A constraint met to this (mm or deg) is met: the solvers' own tolerances are 1e-8 relative.
constexpr double kConstraintTolerance = 1e-6;

int RunOptimize(const OptimizeOptions& options) {
  {
    std::vector<std::string> outputs;
    for (const std::string& path : {options.out, options.report}) {
      if (!path.empty()) outputs.push_back(path);
    }
    if (!options.plot.empty()) {
      for (const std::string& path : PlotPaths(PlotStem(options.plot))) {
        outputs.push_back(path);
      }
    }
    std::vector<std::string> inputs = {options.mechanism};
    if (!options.targets.curves_csv.empty()) inputs.push_back(options.targets.curves_csv);
    if (!options.reference.empty()) inputs.push_back(options.reference);
    CheckOutputPaths(inputs, outputs);
  }
  std::vector<std::unique_ptr<Solver>> solvers;
  for (const std::string& name : options.solvers) {
    solvers.push_back(MakeWholeMechanismSolver(name, {options.max_iterations, true}));
  }
  const RobustLoss loss{ParseRobustLossKind(options.loss), options.loss_scale};
  const std::vector<std::pair<Criterion, double>> max_variation =
      ParseCriterionValues("--max-variation", options.max_variation,
                           "CRITERION=BOUND with a criterion of " + CriterionNameList() +
                               " and a decimal bound of 0 or more (mm or deg)",
                           [](double bound) { return bound >= 0.0; });
  const TargetRequest request = ParseTargetOptions(options.targets);
  const auto& gradients = request.gradients;
  nlohmann::json gradient_json = nlohmann::json::object();
  for (const auto& [criterion, rate] : gradients) gradient_json[std::string(criterion.name)] = rate;
  std::pair<double, double> link_range{0.0, std::numeric_limits<double>::infinity()};
  if (!options.link_length.empty()) {
    const std::string_view text = options.link_length;
    const std::size_t colon = text.find(':');
    const bool ok = colon != std::string_view::npos &&
                    ParseDecimal(text.substr(0, colon), &link_range.first) &&
                    ParseDecimal(text.substr(colon + 1), &link_range.second);
    if (!ok || link_range.first < 0.0 || link_range.first >= link_range.second) {
      throw UsageError("--link-length: expected MIN:MAX in mm with 0 <= MIN < MAX, got " +
                       Quoted(options.link_length));
    }
  }
  // Every joint inside an envelope: the file's, else the default box (docs/optimisation.md).
  std::vector<std::string> defaulted;
  const Mechanism mechanism =
      LoadMechanism(options.mechanism)
          .WithDefaultEnvelopes(limits::kDefaultEnvelopeHalfWidthMm, &defaulted);
  const auto& synthesis = mechanism.description().synthesis;
  const DesignTargets design_targets = MakeDesignTargets(mechanism, request, options.mechanism);
  const std::vector<CriterionTarget>& targets = design_targets.targets;

  // Starts: the design, and for the synthesis block's targets the per-joint synthesis (Ipopt,
  // envelopes enforced) projected into the envelopes (it imposes scaled curves, not given ones).
  std::vector<std::pair<std::string, std::vector<Vec3>>> starts;
  std::optional<WeightedDeviation> per_joint_deviation;
  std::optional<Mechanism> per_joint_mechanism;  // for the plot
  {
    std::vector<Vec3> design;
    for (const ChassisJointInfo& j : mechanism.chassis_joints()) design.push_back(j.position);
    starts.emplace_back("design", design);
  }
  if (request.curves_csv.empty() && synthesis) {
    // The per-joint start imposes what it can: the paper's four and caster.
    SynthesisOptions per_joint_options;
    per_joint_options.scale =
        ScaleCoefficientsOf(*synthesis, mechanism.name(), /*refuse_others=*/false);
    const SynthesisResult per_joint =
        Synthesize(mechanism, *MakeSolver("ipopt"), per_joint_options);
    try {
      per_joint_mechanism.emplace(per_joint.synthesized);
      per_joint_deviation = WeightedRmsDeviation(*per_joint_mechanism, targets);
    } catch (const InputError&) {
      // The per-joint result does not assemble over the travel: no deviation to compare with.
    }
    std::vector<Vec3> fitted;
    for (std::size_t j = 0; j < per_joint.joints.size(); ++j) {
      const Box& box = mechanism.chassis_joints()[j].envelope;
      fitted.push_back(per_joint.joints[j].result.cwiseMax(box.min).cwiseMin(box.max));
    }
    starts.emplace_back("per-joint", fitted);
  }
  {
    const std::vector<std::vector<Vec3>> random =
        RandomStarts(mechanism, options.starts, options.seed);
    for (std::size_t k = 0; k < random.size(); ++k) {
      starts.emplace_back("random-" + std::to_string(k + 1), random[k]);
    }
    if (random.size() < static_cast<std::size_t>(options.starts) && !options.quiet) {
      std::cerr << "suspopt optimize: " << options.starts - static_cast<int>(random.size())
                << " of " << options.starts
                << " random starts found no design that assembles over the travel in 100 draws\n";
    }
  }
  const WeightedDeviation initial = WeightedRmsDeviation(mechanism, targets);

  std::optional<Candidate> best;
  std::vector<Candidate> runs;
  ProgressLine progress(!options.quiet);
  const std::size_t total = solvers.size() * starts.size();
  for (const auto& solver : solvers) {
    for (const auto& [start_name, start] : starts) {
      progress.Show("suspopt optimize: solve " + std::to_string(runs.size() + 1) + " of " +
                    std::to_string(total) + ": " + solver->name() + " from the " + start_name +
                    " start");
      WholeMechanismSpec spec;
      spec.targets = targets;
      spec.start = start;
      spec.loss = loss;
      spec.min_joint_distance_mm = options.min_joint_distance;
      spec.min_link_length_mm = link_range.first;
      spec.max_link_length_mm = link_range.second;
      spec.max_variation = max_variation;
      spec.with_constraints = solver->handles_constraints();
      Candidate candidate{start_name, SolveWholeMechanism(mechanism, spec, *solver), 0.0};
      if (!candidate.solve.joints.empty()) {
        // Every result against the constraints, also where the solver did not take them.
        WholeMechanismSpec check = spec;
        check.with_constraints = true;
        check.bounded = false;
        check.start = candidate.solve.joints;
        const WholeMechanismProblem constrained(mechanism, check);
        candidate.violation = ConstraintViolation(constrained, constrained.start());
      }
      progress.Clear();
      if (!options.quiet) {
        for (std::size_t k = 0; k < candidate.solve.stages.size(); ++k) {
          const bool staged = candidate.solve.stages.size() > 1;
          std::cerr << "suspopt optimize: " << solver->name() << " from the " << start_name
                    << " start" << (staged ? " (" + candidate.solve.stage_names[k] + ")" : "")
                    << ": " << candidate.solve.stages[k].BriefReport() << "\n";
        }
      }
      const double cost = candidate.solve.final().final_cost;
      const bool usable = !candidate.solve.joints.empty() && std::isfinite(cost);
      // A design within the constraints before any outside them; then the lower cost.
      const auto better = [](const Candidate& a, const Candidate& b) {
        const bool a_feasible = a.violation <= kConstraintTolerance;
        const bool b_feasible = b.violation <= kConstraintTolerance;
        if (a_feasible != b_feasible) return a_feasible;
        return a.solve.final().final_cost < b.solve.final().final_cost;
      };
      if (usable && (!best || better(candidate, *best))) best = candidate;
      runs.push_back(std::move(candidate));
    }
  }
  if (!best) {
    std::cerr << "suspopt optimize: " << options.mechanism << ": no solver found a design\n";
    return kSolverFailure;
  }
  const SolverSummary& best_summary = best->solve.final();
  const MechanismDescription result = WithChassisJoints(mechanism, best->solve.joints);
  const Mechanism optimized(result);
  const WeightedDeviation achieved = WeightedRmsDeviation(optimized, targets);
  // The largest deviation from the reference curves, by criterion name.
  std::map<std::string, double> reference_max;
  if (!options.reference.empty()) {
    const std::vector<CriterionTarget> reference =
        TargetsFromCurves(mechanism, ReadCsvTable(options.reference));
    const WeightedDeviation from_reference = WeightedRmsDeviation(optimized, reference);
    for (std::size_t c = 0; c < reference.size(); ++c) {
      reference_max[std::string(reference[c].criterion.name)] = from_reference.max_abs[c];
    }
  }
  const auto reference_of = [&](const std::string& name) -> std::optional<double> {
    const auto found = reference_max.find(name);
    if (found == reference_max.end()) return std::nullopt;
    return found->second;
  };

  nlohmann::json criteria = nlohmann::json::object();
  char line[256];
  std::ostringstream table;
  table << mechanism.name() << " optimized with " << best_summary.solver << " (from the "
        << best->start << " start): " << ToString(best_summary.status) << "\n";
  std::string gradient_text;
  for (const auto& [criterion, rate] : gradients) {
    char item[96];
    std::snprintf(item, sizeof item, "%s%s %g %s/mm", gradient_text.empty() ? "" : ", ",
                  std::string(criterion.name).c_str(), rate, std::string(criterion.unit).c_str());
    gradient_text += item;
  }
  table << "  targets: " << design_targets.source
        << (gradient_text.empty() ? "" : "; gradients: " + gradient_text);
  if (!design_targets.held.empty()) {
    std::string held;
    for (const std::string& name : design_targets.held) held += (held.empty() ? "" : ", ") + name;
    table << "; held at their initial curves: " << held << " (--free releases them)";
  }
  table << "; loss: " << ToString(loss.kind);
  if (loss.kind != RobustLoss::Kind::kNone) table << " (scale " << loss.scale << ")";
  table << "\n  envelopes: " << EnvelopeSource(mechanism, defaulted);
  table << "\n  constraints: R-pair joints at least " << options.min_joint_distance << " mm apart";
  if (!options.link_length.empty()) {
    table << ", link lengths in [" << link_range.first << ", " << link_range.second << "] mm";
  }
  for (const auto& [criterion, epsilon] : max_variation) {
    table << ", |" << criterion.name << "| <= " << epsilon << " " << criterion.unit;
  }
  if (best->violation <= kConstraintTolerance) {
    table << ": met\n";
  } else {
    table << ": VIOLATED by " << best->violation << " (mm or deg; no solver found a design that "
          << "meets them)\n";
  }
  std::snprintf(line, sizeof line, "  %-19s %9s %11s %11s %11s %13s%s\n", "criterion", "tolerance",
                "initial_rms", "per_joint", "result_rms", "result_max",
                options.reference.empty() ? "" : "       ref_max");
  table << line;
  std::snprintf(line, sizeof line, "  %-19s %9s %11s %11s %11s\n", "", "", "[tolerance]",
                "[tolerance]", "[tolerance]");
  table << line;
  for (std::size_t c = 0; c < targets.size(); ++c) {
    const Criterion& criterion = targets[c].criterion;
    const std::string name(criterion.name);
    const bool held = design_targets.IsHeld(name);
    criteria[name] = {
        {"unit", std::string(criterion.unit)},
        {"tolerance", criterion.tolerance},
        {"held", held},
        {"initial_weighted_rms_deviation", initial.per_criterion[c]},
        {"per_joint_weighted_rms_deviation",
         per_joint_deviation ? nlohmann::json(per_joint_deviation->per_criterion[c])
                             : nlohmann::json(nullptr)},
        {"weighted_rms_deviation", achieved.per_criterion[c]},
        {"max_abs_deviation", achieved.max_abs[c]},
        {"reference_max_abs_deviation",
         reference_of(name) ? nlohmann::json(*reference_of(name)) : nlohmann::json(nullptr)}};
    char tolerance[32];
    std::snprintf(tolerance, sizeof tolerance, "%g %s", criterion.tolerance,
                  std::string(criterion.unit).c_str());
    table << Row(
        held ? name + " (held)" : name, tolerance, initial.per_criterion[c],
        per_joint_deviation ? std::optional(per_joint_deviation->per_criterion[c]) : std::nullopt,
        achieved.per_criterion[c], WithUnit(achieved.max_abs[c], criterion),
        WithUnit(reference_of(name), criterion));
  }
  table << Row("total", "", initial.total,
               per_joint_deviation ? std::optional(per_joint_deviation->total) : std::nullopt,
               achieved.total, "", "");
  nlohmann::json joints = nlohmann::json::array();
  std::snprintf(line, sizeof line, "  %-20s %28s %28s %10s %7s\n", "joint", "initial [mm]",
                "result [mm]", "moved [mm]", "inside");
  table << line;
  for (std::size_t j = 0; j < mechanism.chassis_joints().size(); ++j) {
    const ChassisJointInfo& info = mechanism.chassis_joints()[j];
    const Vec3& a = info.position;
    const Vec3& b = optimized.chassis_joints()[j].position;
    const double violation = info.envelope.Violation(b);
    joints.push_back({{"id", info.id},
                      {"initial", {a.x(), a.y(), a.z()}},
                      {"result", {b.x(), b.y(), b.z()}},
                      {"moved_mm", (b - a).norm()},
                      {"inside_envelope", violation <= Box::kTolerance},
                      {"envelope_violation_mm", violation}});
    char from[64], to[64];
    std::snprintf(from, sizeof from, "(%.2f, %.2f, %.2f)", a.x(), a.y(), a.z());
    std::snprintf(to, sizeof to, "(%.2f, %.2f, %.2f)", b.x(), b.y(), b.z());
    std::snprintf(line, sizeof line, "  %-20s %28s %28s %10.2f %7s\n", info.id.c_str(), from, to,
                  (b - a).norm(), violation <= Box::kTolerance ? "yes" : "NO");
    table << line;
  }
  nlohmann::json run_records = nlohmann::json::array();
  for (const Candidate& c : runs) {
    for (std::size_t k = 0; k < c.solve.stages.size(); ++k) {
      run_records.push_back({{"start", c.start},
                             {"stage", c.solve.stage_names[k]},
                             {"constraint_violation", c.violation},
                             {"summary", ToJson(c.solve.stages[k])}});
    }
  }
  const nlohmann::json report = {
      {"mechanism", mechanism.name()},
      {"solver", best_summary.solver},
      {"start", best->start},
      {"status", ToString(best_summary.status)},
      {"targets", !request.curves_csv.empty() ? nlohmann::json(request.curves_csv)
                  : synthesis                 ? nlohmann::json("synthesis.scale")
                                              : nlohmann::json("gradients")},
      {"held", design_targets.held},
      {"envelopes",
       {{"source", EnvelopeSource(mechanism, defaulted)},
        {"default_half_width_mm", limits::kDefaultEnvelopeHalfWidthMm},
        {"defaulted", defaulted}}},
      {"gradients", gradient_json},
      {"loss", {{"kind", std::string(ToString(loss.kind))}, {"scale", loss.scale}}},
      {"criteria", criteria},
      {"weighted_rms_deviation", achieved.total},
      {"initial_weighted_rms_deviation", initial.total},
      {"per_joint_weighted_rms_deviation",
       per_joint_deviation ? nlohmann::json(per_joint_deviation->total) : nlohmann::json(nullptr)},
      {"joints", joints},
      {"constraints",
       {{"min_joint_distance_mm", options.min_joint_distance},
        {"link_length_mm", options.link_length.empty()
                               ? nlohmann::json(nullptr)
                               : nlohmann::json({link_range.first, link_range.second})},
        {"max_variation",
         [&] {
           nlohmann::json bounds = nlohmann::json::object();
           for (const auto& [criterion, epsilon] : max_variation) {
             bounds[std::string(criterion.name)] = epsilon;
           }
           return bounds;
         }()},
        {"violation", best->violation},
        {"satisfied", best->violation <= kConstraintTolerance}}},
      {"solver_summary", ToJson(best_summary)},
      {"runs", run_records}};
  if (!options.report.empty()) WriteOutputFile(options.report, report.dump(1) + "\n");
  if (!options.plot.empty()) {
    const std::vector<std::vector<double>> initial_curves = CriterionCurves(mechanism, targets);
    const std::vector<std::vector<double>> result_curves = CriterionCurves(optimized, targets);
    std::optional<std::vector<std::vector<double>>> per_joint_curves;
    if (per_joint_deviation) per_joint_curves = CriterionCurves(*per_joint_mechanism, targets);
    std::vector<CurvePanel> panels;
    for (std::size_t c = 0; c < targets.size(); ++c) {
      const Criterion& criterion = targets[c].criterion;
      CurvePanel panel{
          .title = std::string(criterion.name) + " variation (" + std::string(criterion.sign) + ")",
          .unit = std::string(criterion.unit),
          .series = {{"initial", initial_curves[c], "lw 2 lc rgb 'black'"},
                     {"target", targets[c].target, "lw 2 dt 2 lc rgb '#777777'"}}};
      if (per_joint_curves) {
        panel.series.push_back(
            {"per-joint synthesis", (*per_joint_curves)[c], "lw 1.5 lc rgb '#1f77b4'"});
      }
      panel.series.push_back({"result", result_curves[c], "lw 2 lc rgb '#d62728'"});
      panels.push_back(std::move(panel));
    }
    PlotCurvePanels(
        mechanism.name() + ": whole-mechanism optimisation (" + best_summary.solver + ")",
        TravelGrid::FromRange(mechanism.description().travel).travel, panels,
        PlotStem(options.plot));
  }
  if (!options.out.empty()) {
    std::ostringstream file;
    WriteMechanismFile(result, file, "optimized by suspopt optimize with " + best_summary.solver);
    WriteOutputFile(options.out, file.str());
  }
  if (!options.quiet) std::cout << table.str();
  if (best->violation > kConstraintTolerance) {
    std::cerr << "suspopt optimize: " << options.mechanism << ": the best design ("
              << best_summary.solver << " from the " << best->start
              << " start) breaks the constraints by " << best->violation << " (mm or deg)\n";
    return kSolverFailure;
  }
  if (!best_summary.converged() && !TargetsMet(achieved, targets)) {
    std::cerr << "suspopt optimize: " << options.mechanism << ": the best design ("
              << best_summary.solver << " from the " << best->start
              << " start) did not converge: " << ToString(best_summary.status) << ": "
              << Printable(best_summary.message, 200) << "\n";
    return kSolverFailure;
  }
  return kSuccess;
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
      ->check(CLI::IsMember({"none", "huber", "cauchy"}))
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
  cmd->add_option(
         "--min-joint-distance", options->min_joint_distance,
         "Least distance between the two chassis joints of an RS or RR link, mm (0: none); "
         "a constraint for ipopt and nlopt-slsqp, checked for every result")
      ->check(FiniteNumber(0.0, 1e5, /*min_inclusive=*/true))
      ->capture_default_str();
  cmd->add_option("--link-length", options->link_length,
                  "MIN:MAX: every link length (a carrier point to its chassis joint at design), "
                  "mm; a constraint as --min-joint-distance");
  AddListOption(cmd, "--max-variation", &options->max_variation,
                "CRITERION=BOUND,...: |variation from design| of the criterion at most BOUND "
                "(mm or deg) at every position (an epsilon-constraint, as --min-joint-distance)");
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
