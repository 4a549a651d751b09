#include "usecases/optimize.h"

#include <cmath>
#include <cstdio>
#include <limits>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>

#include "core/common/error.h"
#include "core/common/input_limits.h"
#include "core/common/names.h"
#include "core/io/mechanism_file.h"
#include "problems/mechanism_synthesis.h"
#include "problems/whole_mechanism_solve.h"
#include "solvers/solver_registry.h"

namespace suspopt {
namespace {

// A target is met when its largest deviation is a thousandth of its tolerance (1 µm, 1e-4 deg):
// a solve that stopped at its iteration limit there has done what was asked.
bool TargetsMet(const WeightedDeviation& achieved, const std::vector<CriterionTarget>& targets) {
  for (std::size_t c = 0; c < targets.size(); ++c) {
    if (!(achieved.max_abs[c] <= 1e-3 * targets[c].criterion.tolerance)) return false;
  }
  return true;
}

// The starts: the design, and for the synthesis block's targets the per-joint synthesis (Ipopt,
// envelopes enforced) projected into the envelopes (it imposes scaled curves, not given ones);
// then the random ones.
std::vector<std::pair<std::string, std::vector<Vec3>>> Starts(const OptimizeSpec& spec,
                                                              OptimizeResult* result) {
  const Mechanism& mechanism = result->initial.mechanism;
  std::vector<std::pair<std::string, std::vector<Vec3>>> starts;
  std::vector<Vec3> design;
  for (const ChassisJointInfo& j : mechanism.chassis_joints()) design.push_back(j.position);
  starts.emplace_back("design", design);
  const auto& synthesis = mechanism.description().synthesis;
  if (spec.targets.curves_csv.empty() && synthesis) {
    // The per-joint start imposes what it can: the paper's four and caster.
    SynthesisOptions per_joint_options;
    per_joint_options.scale =
        ScaleCoefficientsOf(*synthesis, mechanism.name(), /*refuse_others=*/false);
    const SynthesisResult per_joint =
        Synthesize(mechanism, *MakeSolver("ipopt", {0, spec.isolate_ipopt}), per_joint_options);
    try {
      result->per_joint.emplace(per_joint.synthesized);
      result->per_joint_deviation =
          WeightedRmsDeviation(*result->per_joint, result->targets.targets);
    } catch (const InputError&) {
      // The per-joint result does not assemble over the travel: no deviation to compare with.
      result->per_joint.reset();
    }
    std::vector<Vec3> fitted;
    for (std::size_t j = 0; j < per_joint.joints.size(); ++j) {
      const Box& box = mechanism.chassis_joints()[j].envelope;
      fitted.push_back(per_joint.joints[j].result.cwiseMax(box.min).cwiseMin(box.max));
    }
    starts.emplace_back("per-joint", fitted);
  }
  const std::vector<std::vector<Vec3>> random =
      RandomStarts(mechanism, spec.random_starts, spec.seed);
  result->random_starts_found = static_cast<int>(random.size());
  for (std::size_t k = 0; k < random.size(); ++k) {
    starts.emplace_back("random-" + std::to_string(k + 1), random[k]);
  }
  return starts;
}

// A design within the constraints before any outside them; then the lower cost.
bool Better(const OptimizeRun& a, const OptimizeRun& b) {
  const bool a_feasible = a.violation <= kConstraintTolerance;
  const bool b_feasible = b.violation <= kConstraintTolerance;
  if (a_feasible != b_feasible) return a_feasible;
  return a.solve.final().final_cost < b.solve.final().final_cost;
}

// `value` with the criterion's unit: "5.33e-11 mm".
std::string WithUnit(std::optional<double> value, const Criterion& criterion) {
  if (!value) return "";
  char text[48];
  std::snprintf(text, sizeof text, "%.3g %s", *value, std::string(criterion.unit).c_str());
  return text;
}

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

nlohmann::json OrNull(const std::optional<double>& value) {
  return value ? nlohmann::json(*value) : nlohmann::json(nullptr);
}

}  // namespace

std::string_view ToString(OptimizeStatus status) {
  switch (status) {
    case OptimizeStatus::kConverged:
      return "converged";
    case OptimizeStatus::kNoDesign:
      return "no_design";
    case OptimizeStatus::kConstraintsViolated:
      return "constraints_violated";
    case OptimizeStatus::kNotConverged:
      return "not_converged";
  }
  return "no_design";
}

bool OptimizeResult::constraints_met() const {
  return status != OptimizeStatus::kNoDesign && best_run().violation <= kConstraintTolerance;
}

OptimizeResult Optimize(const Mechanism& mechanism, const OptimizeSpec& spec) {
  std::vector<std::unique_ptr<Solver>> solvers;
  for (const std::string& name : spec.solvers) {
    solvers.push_back(MakeWholeMechanismSolver(name, {spec.max_iterations, spec.isolate_ipopt}));
  }
  OptimizeResult result{.initial = WithEnvelopes(mechanism)};
  const Mechanism& initial = result.initial.mechanism;
  result.targets = MakeDesignTargets(initial, spec.targets, spec.mechanism_path);
  const std::vector<CriterionTarget>& targets = result.targets.targets;
  const auto starts = Starts(spec, &result);
  result.initial_deviation = WeightedRmsDeviation(initial, targets);

  const std::size_t total = solvers.size() * starts.size();
  std::optional<std::size_t> best;
  for (const auto& solver : solvers) {
    for (const auto& [start_name, start] : starts) {
      if (spec.on_solve) spec.on_solve(result.runs.size() + 1, total, solver->name(), start_name);
      WholeMechanismSpec problem{
          .targets = targets,
          .start = start,
          .loss = spec.loss,
          .with_constraints = solver->handles_constraints(),
          .min_joint_distance_mm = spec.min_joint_distance_mm,
          .min_link_length_mm = spec.link_length_mm ? spec.link_length_mm->first : 0.0,
          .max_link_length_mm = spec.link_length_mm ? spec.link_length_mm->second
                                                    : std::numeric_limits<double>::infinity(),
          .max_variation = spec.max_variation,
          .newton = {}};
      OptimizeRun run{.solver = solver->name(),
                      .start = start_name,
                      .solve = SolveWholeMechanism(initial, problem, *solver),
                      .violation = std::numeric_limits<double>::infinity()};
      if (!run.solve.joints.empty()) {
        // Every result against the constraints, also where the solver did not take them.
        WholeMechanismSpec check = problem;
        check.with_constraints = true;
        check.bounded = false;
        check.start = run.solve.joints;
        const WholeMechanismProblem constrained(initial, check);
        run.violation = ConstraintViolation(constrained, constrained.start());
      }
      if (spec.on_run) spec.on_run(run);
      const bool usable = !run.solve.joints.empty() && std::isfinite(run.solve.final().final_cost);
      result.runs.push_back(std::move(run));
      if (usable && (!best || Better(result.runs.back(), result.runs[*best]))) {
        best = result.runs.size() - 1;
      }
    }
  }
  if (!best) return result;
  result.best = *best;
  result.result.emplace(WithChassisJoints(initial, result.best_run().solve.joints));
  result.deviation = WeightedRmsDeviation(*result.result, targets);
  result.reference_max.assign(targets.size(), std::nullopt);
  if (!spec.reference.empty()) {
    const WeightedDeviation from_reference = WeightedRmsDeviation(*result.result, spec.reference);
    for (std::size_t c = 0; c < targets.size(); ++c) {
      for (std::size_t r = 0; r < spec.reference.size(); ++r) {
        if (spec.reference[r].criterion.name == targets[c].criterion.name) {
          result.reference_max[c] = from_reference.max_abs[r];
        }
      }
    }
  }
  const SolverSummary& summary = result.best_run().solve.final();
  if (result.best_run().violation > kConstraintTolerance) {
    result.status = OptimizeStatus::kConstraintsViolated;
  } else if (!summary.converged() && !TargetsMet(result.deviation, targets)) {
    result.status = OptimizeStatus::kNotConverged;
  } else {
    result.status = OptimizeStatus::kConverged;
  }
  return result;
}

namespace {

nlohmann::json CriteriaJson(const OptimizeResult& result) {
  const std::vector<CriterionTarget>& targets = result.targets.targets;
  nlohmann::json criteria = nlohmann::json::object();
  for (std::size_t c = 0; c < targets.size(); ++c) {
    const Criterion& criterion = targets[c].criterion;
    const std::string name(criterion.name);
    criteria[name] = {
        {"unit", std::string(criterion.unit)},
        {"tolerance", criterion.tolerance},
        {"held", result.targets.IsHeld(name)},
        {"initial_weighted_rms_deviation", result.initial_deviation.per_criterion[c]},
        {"per_joint_weighted_rms_deviation",
         result.per_joint_deviation ? nlohmann::json(result.per_joint_deviation->per_criterion[c])
                                    : nlohmann::json(nullptr)},
        {"weighted_rms_deviation", result.deviation.per_criterion[c]},
        {"max_abs_deviation", result.deviation.max_abs[c]},
        {"reference_max_abs_deviation", OrNull(result.reference_max[c])}};
  }
  return criteria;
}

nlohmann::json JointsJson(const OptimizeResult& result) {
  const Mechanism& mechanism = result.initial.mechanism;
  nlohmann::json joints = nlohmann::json::array();
  for (std::size_t j = 0; j < mechanism.chassis_joints().size(); ++j) {
    const ChassisJointInfo& info = mechanism.chassis_joints()[j];
    const Vec3& a = info.position;
    const Vec3& b = result.result->chassis_joints()[j].position;
    const double violation = info.envelope.Violation(b);
    joints.push_back({{"id", info.id},
                      {"initial", {a.x(), a.y(), a.z()}},
                      {"result", {b.x(), b.y(), b.z()}},
                      {"moved_mm", (b - a).norm()},
                      {"inside_envelope", violation <= Box::kTolerance},
                      {"envelope_violation_mm", violation}});
  }
  return joints;
}

nlohmann::json RunsJson(const OptimizeResult& result) {
  nlohmann::json runs = nlohmann::json::array();
  for (const OptimizeRun& run : result.runs) {
    for (std::size_t k = 0; k < run.solve.stages.size(); ++k) {
      runs.push_back({{"start", run.start},
                      {"stage", run.solve.stage_names[k]},
                      {"constraint_violation", run.violation},
                      {"summary", ToJson(run.solve.stages[k])}});
    }
  }
  return runs;
}

nlohmann::json ConstraintsJson(const OptimizeResult& result, const OptimizeSpec& spec) {
  nlohmann::json max_variation = nlohmann::json::object();
  for (const auto& [criterion, epsilon] : spec.max_variation) {
    max_variation[std::string(criterion.name)] = epsilon;
  }
  return {{"min_joint_distance_mm", spec.min_joint_distance_mm},
          {"link_length_mm", spec.link_length_mm ? nlohmann::json({spec.link_length_mm->first,
                                                                   spec.link_length_mm->second})
                                                 : nlohmann::json(nullptr)},
          {"max_variation", max_variation},
          {"violation", result.best_run().violation},
          {"satisfied", result.constraints_met()}};
}

}  // namespace

nlohmann::json ToJson(const OptimizeResult& result, const OptimizeSpec& spec) {
  const Mechanism& mechanism = result.initial.mechanism;
  const OptimizeRun& best = result.best_run();
  const SolverSummary& best_summary = best.solve.final();
  nlohmann::json gradients = nlohmann::json::object();
  for (const auto& [criterion, rate] : spec.targets.gradients) {
    gradients[std::string(criterion.name)] = rate;
  }
  return {{"command", "optimize"},
          {"mechanism", mechanism.name()},
          {"mechanism_file", MechanismFileText(mechanism.description())},
          {"solver", best_summary.solver},
          {"start", best.start},
          {"status", ToString(best_summary.status)},
          {"targets", !spec.targets.curves_csv.empty()    ? nlohmann::json(spec.targets.curves_csv)
                      : mechanism.description().synthesis ? nlohmann::json("synthesis.scale")
                                                          : nlohmann::json("gradients")},
          {"held", result.targets.held},
          {"envelopes",
           {{"source", result.initial.source()},
            {"default_half_width_mm", limits::kDefaultEnvelopeHalfWidthMm},
            {"defaulted", result.initial.defaulted}}},
          {"gradients", gradients},
          {"loss", {{"kind", std::string(ToString(spec.loss.kind))}, {"scale", spec.loss.scale}}},
          {"criteria", CriteriaJson(result)},
          {"weighted_rms_deviation", result.deviation.total},
          {"initial_weighted_rms_deviation", result.initial_deviation.total},
          {"per_joint_weighted_rms_deviation",
           result.per_joint_deviation ? nlohmann::json(result.per_joint_deviation->total)
                                      : nlohmann::json(nullptr)},
          {"joints", JointsJson(result)},
          {"constraints", ConstraintsJson(result, spec)},
          {"solver_summary", ToJson(best_summary)},
          {"runs", RunsJson(result)}};
}

namespace {

// The table's lines before its criteria: what was aimed at, the envelopes, the constraints.
void TableHeading(const OptimizeResult& result, const OptimizeSpec& spec, std::ostream& table) {
  const OptimizeRun& best = result.best_run();
  const SolverSummary& best_summary = best.solve.final();
  table << result.initial.mechanism.name() << " optimized with " << best_summary.solver
        << " (from the " << best.start << " start): " << ToString(best_summary.status) << "\n";
  std::string gradient_text;
  for (const auto& [criterion, rate] : spec.targets.gradients) {
    char item[96];
    std::snprintf(item, sizeof item, "%s%s %g %s/mm", gradient_text.empty() ? "" : ", ",
                  std::string(criterion.name).c_str(), rate, std::string(criterion.unit).c_str());
    gradient_text += item;
  }
  table << "  targets: " << result.targets.source
        << (gradient_text.empty() ? "" : "; gradients: " + gradient_text);
  if (!result.targets.held.empty()) {
    std::string held;
    for (const std::string& name : result.targets.held) {
      held += (held.empty() ? "" : ", ") + name;
    }
    table << "; held at their initial curves: " << held << " (--free releases them)";
  }
  table << "; loss: " << ToString(spec.loss.kind);
  if (spec.loss.kind != RobustLoss::Kind::kNone) table << " (scale " << spec.loss.scale << ")";
  table << "\n  envelopes: " << result.initial.source();
  table << "\n  constraints: R-pair joints at least " << spec.min_joint_distance_mm << " mm apart";
  if (spec.link_length_mm) {
    table << ", link lengths in [" << spec.link_length_mm->first << ", "
          << spec.link_length_mm->second << "] mm";
  }
  for (const auto& [criterion, epsilon] : spec.max_variation) {
    table << ", |" << criterion.name << "| <= " << epsilon << " " << criterion.unit;
  }
  if (result.constraints_met()) {
    table << ": met\n";
  } else {
    table << ": VIOLATED by " << best.violation << " (mm or deg; no solver found a design that "
          << "meets them)\n";
  }
}

// A row per criterion and the total: deviations initial, per joint and of the result.
void CriteriaRows(const OptimizeResult& result, bool with_reference, std::ostream& table) {
  char line[256];
  std::snprintf(line, sizeof line, "  %-19s %9s %11s %11s %11s %13s%s\n", "criterion", "tolerance",
                "initial_rms", "per_joint", "result_rms", "result_max",
                with_reference ? "       ref_max" : "");
  table << line;
  std::snprintf(line, sizeof line, "  %-19s %9s %11s %11s %11s\n", "", "", "[tolerance]",
                "[tolerance]", "[tolerance]");
  table << line;
  const std::vector<CriterionTarget>& targets = result.targets.targets;
  const auto& per_joint = result.per_joint_deviation;
  for (std::size_t c = 0; c < targets.size(); ++c) {
    const Criterion& criterion = targets[c].criterion;
    const std::string name(criterion.name);
    char tolerance[32];
    std::snprintf(tolerance, sizeof tolerance, "%g %s", criterion.tolerance,
                  std::string(criterion.unit).c_str());
    table << Row(result.targets.IsHeld(name) ? name + " (held)" : name, tolerance,
                 result.initial_deviation.per_criterion[c],
                 per_joint ? std::optional(per_joint->per_criterion[c]) : std::nullopt,
                 result.deviation.per_criterion[c],
                 WithUnit(result.deviation.max_abs[c], criterion),
                 WithUnit(result.reference_max[c], criterion));
  }
  table << Row("total", "", result.initial_deviation.total,
               per_joint ? std::optional(per_joint->total) : std::nullopt, result.deviation.total,
               "", "");
}

// A row per chassis joint: where it was, where it is, how far it moved, inside its envelope.
void JointRows(const OptimizeResult& result, std::ostream& table) {
  char line[256];
  std::snprintf(line, sizeof line, "  %-20s %28s %28s %10s %7s\n", "joint", "initial [mm]",
                "result [mm]", "moved [mm]", "inside");
  table << line;
  const Mechanism& mechanism = result.initial.mechanism;
  for (std::size_t j = 0; j < mechanism.chassis_joints().size(); ++j) {
    const ChassisJointInfo& info = mechanism.chassis_joints()[j];
    const Vec3& a = info.position;
    const Vec3& b = result.result->chassis_joints()[j].position;
    const double violation = info.envelope.Violation(b);
    char from[64], to[64];
    std::snprintf(from, sizeof from, "(%.2f, %.2f, %.2f)", a.x(), a.y(), a.z());
    std::snprintf(to, sizeof to, "(%.2f, %.2f, %.2f)", b.x(), b.y(), b.z());
    std::snprintf(line, sizeof line, "  %-20s %28s %28s %10.2f %7s\n", info.id.c_str(), from, to,
                  (b - a).norm(), violation <= Box::kTolerance ? "yes" : "NO");
    table << line;
  }
}

}  // namespace

std::string OptimizeTable(const OptimizeResult& result, const OptimizeSpec& spec) {
  std::ostringstream table;
  TableHeading(result, spec, table);
  CriteriaRows(result, !spec.reference.empty(), table);
  JointRows(result, table);
  return table.str();
}

std::vector<std::string> RunLines(const OptimizeRun& run) {
  std::vector<std::string> lines;
  const bool staged = run.solve.stages.size() > 1;
  for (std::size_t k = 0; k < run.solve.stages.size(); ++k) {
    lines.push_back(run.solver + " from the " + run.start + " start" +
                    (staged ? " (" + run.solve.stage_names[k] + ")" : "") + ": " +
                    run.solve.stages[k].BriefReport());
  }
  return lines;
}

std::string FailureLine(const OptimizeResult& result, const OptimizeSpec& spec) {
  if (result.status == OptimizeStatus::kConverged) return {};
  if (result.status == OptimizeStatus::kNoDesign) {
    return spec.mechanism_path + ": no solver found a design";
  }
  const OptimizeRun& best = result.best_run();
  const std::string which = spec.mechanism_path + ": the best design (" + best.solver +
                            " from the " + best.start + " start)";
  if (result.status == OptimizeStatus::kConstraintsViolated) {
    std::ostringstream line;
    line << which << " breaks the constraints by " << best.violation << " (mm or deg)";
    return line.str();
  }
  const SolverSummary& summary = best.solve.final();
  return which + " did not converge: " + ToString(summary.status) + ": " +
         Printable(summary.message, 200);
}

}  // namespace suspopt
