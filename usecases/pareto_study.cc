#include "usecases/pareto_study.h"

#include <algorithm>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <sstream>

#include "core/common/error.h"
#include "core/common/input_limits.h"
#include "core/common/names.h"
#include "core/io/mechanism_file.h"
#include "solvers/solver_registry.h"

namespace suspopt {
namespace {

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

// The targets of the chosen criteria, in their order (every target's without a choice).
std::vector<CriterionTarget> ChosenTargets(const std::vector<CriterionTarget>& all,
                                           const std::vector<std::string>& chosen) {
  if (chosen.empty()) return all;
  std::vector<CriterionTarget> targets;
  for (const std::string& name : chosen) {
    const auto found = std::find_if(
        all.begin(), all.end(), [&](const CriterionTarget& t) { return t.criterion.name == name; });
    if (found == all.end()) {
      std::string known;
      for (const CriterionTarget& t : all) {
        known += (known.empty() ? "" : ", ") + std::string(t.criterion.name);
      }
      throw SpecError("ParetoStudySpec", "objectives",
                      "no target for '" + name + "' (the targets are " + known + ")");
    }
    targets.push_back(*found);
  }
  return targets;
}

}  // namespace

void CheckParetoObjectives(const std::vector<std::string>& names) {
  for (const std::string& name : names) {
    if (FindCriterion(name) == nullptr) {
      throw SpecError(
          "ParetoStudySpec", "objectives",
          "unknown criterion " + Quoted(name) + " (known: " + CriterionNameList() + ")");
    }
  }
}

std::size_t ParetoReport::BestIn(std::size_t k) const {
  std::size_t best = 0;
  for (std::size_t d = 1; d < search.front.size(); ++d) {
    if (search.front[d].objectives[k] < search.front[best].objectives[k]) best = d;
  }
  return best;
}

ParetoStudy::ParetoStudy(const Mechanism& mechanism, ParetoStudySpec spec)
    : spec_(std::move(spec)), initial_(WithEnvelopes(mechanism)) {
  CheckParetoObjectives(spec_.objectives);
  // The polish's solver, and SLSQP for the anchors' ε-constraint steps (both in this process:
  // they run on several threads).
  if (spec_.polish != "none") {
    polisher_ = MakeWholeMechanismSolver(spec_.polish, {spec_.polish_iterations, false});
    constrained_polisher_ =
        MakeWholeMechanismSolver("nlopt-slsqp", {spec_.polish_iterations, false});
  }
  targets_ = MakeDesignTargets(initial_.mechanism, spec_.targets, spec_.mechanism_path);
  WholeMechanismSpec problem;
  problem.targets = ChosenTargets(targets_.targets, spec_.objectives);
  if (problem.targets.size() < 2) {
    throw SpecError("ParetoStudySpec", "objectives",
                    "a Pareto front needs at least two objectives");
  }
  if (!spec_.reference.empty() && spec_.reference.size() != problem.targets.size()) {
    throw SpecError("ParetoStudySpec", "reference",
                    std::to_string(problem.targets.size()) +
                        " values expected (one per objective), got " +
                        std::to_string(spec_.reference.size()));
  }
  // What the command line's checks refuse, refused here too for every other caller.
  for (const double r : spec_.reference) {
    if (!(r > 0.0 && r <= kMaxParetoReference)) {
      throw SpecError("ParetoStudySpec", "reference", "every value must be a number in (0, 1e11]");
    }
  }
  if (spec_.polish_iterations < 1 || spec_.polish_iterations > limits::kMaxFitIterations) {
    throw SpecError("ParetoStudySpec", "polish_iterations",
                    "1 to " + std::to_string(limits::kMaxFitIterations) + ", got " +
                        std::to_string(spec_.polish_iterations));
  }
  objectives_ = std::make_unique<DesignObjectives>(initial_.mechanism, problem, spec_.measure);
  names_ = objectives_->names();
  ParetoOptions search{.population = spec_.population,
                       .generations = spec_.generations,
                       .seed = spec_.seed,
                       .threads = spec_.threads,
                       .polisher = polisher_.get(),
                       .constrained_polisher = constrained_polisher_.get()};
  if (const auto refusal = RefuseParetoOptions(*objectives_, search)) {
    if (refusal->option.empty()) throw InputError(refusal->reason);
    throw SpecError("ParetoStudySpec", refusal->option, refusal->reason);
  }
}

ParetoReport ParetoStudy::Run() const {
  ParetoOptions search{.population = spec_.population,
                       .generations = spec_.generations,
                       .seed = spec_.seed,
                       .threads = spec_.threads,
                       .polisher = polisher_.get(),
                       .constrained_polisher = constrained_polisher_.get(),
                       .progress = spec_.progress};
  const Mechanism& mechanism = initial_.mechanism;
  ParetoReport report{.mechanism = mechanism.name(),
                      .mechanism_file = MechanismFileText(mechanism.description()),
                      .names = names_,
                      .search = ParetoSearch(*objectives_, search),
                      .targets_source = targets_.source,
                      .held = targets_.held,
                      .envelopes = initial_.source(),
                      .defaulted = initial_.defaulted};
  for (const ChassisJointInfo& j : mechanism.chassis_joints()) report.joint_ids.push_back(j.id);
  for (const CriterionTarget& t : objectives_->targets()) {
    char unit[64];
    if (spec_.measure == DeviationMeasure::kRms) {
      std::snprintf(unit, sizeof unit, "tolerances of %g %s", t.criterion.tolerance,
                    std::string(t.criterion.unit).c_str());
    } else {
      std::snprintf(unit, sizeof unit, "%s", std::string(t.criterion.unit).c_str());
    }
    report.units.push_back(unit);
  }
  const ParetoResult& result = report.search;
  for (const ParetoDesign& d : result.front) {
    report.joints.push_back(objectives_->Joints(d.parameters.data()));
    report.designs.push_back(WithChassisJoints(mechanism, report.joints.back()));
  }
  if (result.front.empty()) return report;
  report.initial_assembles = result.initial_objectives[0] < kUnassembledObjective;
  std::vector<std::vector<double>> points;
  for (const ParetoDesign& d : result.front) points.push_back(d.objectives);
  HypervolumeReference reference = ReferenceFor(result, spec_.reference);
  report.reference = std::move(reference.point);
  report.reference_kind = std::move(reference.kind);
  report.hypervolume = Hypervolume(points, report.reference, &report.designs_counted);
  return report;
}

std::string FrontCsv(const ParetoReport& report) {
  std::ostringstream csv;
  csv << "design";
  for (const std::string& n : report.names) csv << "," << n;
  for (const std::string& id : report.joint_ids) {
    for (const char* axis : {"x", "y", "z"}) csv << "," << id << "_" << axis << "_mm";
  }
  csv << "\n";
  for (std::size_t d = 0; d < report.search.front.size(); ++d) {
    csv << d;
    for (double f : report.search.front[d].objectives) csv << "," << Number(f);
    for (const Vec3& p : report.joints[d]) {
      csv << "," << Number(p.x()) << "," << Number(p.y()) << "," << Number(p.z());
    }
    csv << "\n";
  }
  return csv.str();
}

nlohmann::json ToJson(const ParetoReport& report, const ParetoStudySpec& spec) {
  const ParetoResult& result = report.search;
  const std::vector<std::string>& names = report.names;
  nlohmann::json front = nlohmann::json::array();
  for (std::size_t d = 0; d < result.front.size(); ++d) {
    nlohmann::json row = {{"design", d}, {"origin", std::string(ToString(result.front[d].origin))}};
    for (std::size_t k = 0; k < names.size(); ++k) row[names[k]] = result.front[d].objectives[k];
    nlohmann::json joints = nlohmann::json::array();
    for (const Vec3& p : report.joints[d]) joints.push_back({p.x(), p.y(), p.z()});
    row["joints"] = std::move(joints);
    front.push_back(row);
  }
  nlohmann::json best = nlohmann::json::object();
  nlohmann::json initial = nlohmann::json::object();
  for (std::size_t k = 0; k < names.size(); ++k) {
    const std::size_t arg = report.BestIn(k);
    best[names[k]] = {{"value", result.front[arg].objectives[k]}, {"design", arg}};
    initial[names[k]] = report.initial_assembles ? nlohmann::json(result.initial_objectives[k])
                                                 : nlohmann::json(nullptr);
  }
  const double rate = result.evaluation_seconds > 0.0
                          ? static_cast<double>(result.evaluations) / result.evaluation_seconds
                          : 0.0;
  return {{"command", "pareto"},
          {"mechanism", report.mechanism},
          {"mechanism_file", report.mechanism_file},
          {"joint_ids", report.joint_ids},
          {"objectives", names},
          {"measure", std::string(ToString(spec.measure))},
          {"algorithm",
           {{"name", "nsga2"},
            {"population", spec.population},
            {"generations", spec.generations},
            {"seed", spec.seed},
            {"threads", spec.threads}}},
          {"polish", spec.polish},
          {"targets", report.targets_source},
          {"held", report.held},
          {"envelopes", {{"source", report.envelopes}, {"defaulted", report.defaulted}}},
          {"initial", initial},
          {"hypervolume",
           {{"value", report.hypervolume},
            {"reference", report.reference},
            {"reference_kind", report.reference_kind},
            {"designs_counted", report.designs_counted}}},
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
          {"front", front}};
}

std::string ParetoTable(const ParetoReport& report, const ParetoStudySpec& spec) {
  const ParetoResult& result = report.search;
  const std::vector<std::string>& names = report.names;
  const double rate = result.evaluation_seconds > 0.0
                          ? static_cast<double>(result.evaluations) / result.evaluation_seconds
                          : 0.0;
  std::ostringstream table;
  table << report.mechanism << ": Pareto front of " << names.size() << " objectives (NSGA-II, "
        << "population " << spec.population << ", " << spec.generations << " generations, seed "
        << spec.seed << "; polish: " << spec.polish << ")\n";
  table << "  targets: " << report.targets_source;
  if (!report.held.empty()) {
    std::string held;
    for (const std::string& name : report.held) held += (held.empty() ? "" : ", ") + name;
    table << "; held at their initial curves: " << held;
  }
  table << "\n  envelopes: " << report.envelopes << "\n";
  table << "  designs on the front: " << result.front.size() << " (" << result.front_from_polish
        << " from the polish)\n";
  table << "  evaluations: " << result.evaluations << " in " << Short(result.evaluation_seconds)
        << " s on " << spec.threads << " thread" << (spec.threads == 1 ? "" : "s") << " ("
        << Short(rate) << " per second), " << result.unassembled_evaluations
        << " did not assemble\n";
  if (spec.polish != "none") {
    table << "  polish: " << result.polish_solves << " solves, " << result.polish_calls
          << " problem calls in " << Short(result.polish_seconds) << " s\n";
  }
  table << "  hypervolume: " << Short(report.hypervolume) << " against (";
  for (std::size_t k = 0; k < report.reference.size(); ++k) {
    table << (k ? ", " : "") << Short(report.reference[k]);
  }
  table << ") (" << report.reference_kind << "), " << report.designs_counted << " of "
        << result.front.size() << " designs inside it\n";
  table << "  "
        << "objective" << std::string(20 - 9, ' ') << "   initial      best  design  unit\n";
  for (std::size_t k = 0; k < names.size(); ++k) {
    const std::size_t arg = report.BestIn(k);
    char line[160];
    std::snprintf(line, sizeof line, "  %-20s %9s %9s %7zu  %s\n", names[k].c_str(),
                  report.initial_assembles ? Short(result.initial_objectives[k]).c_str() : "-",
                  Short(result.front[arg].objectives[k]).c_str(), arg, report.units[k].c_str());
    table << line;
  }
  return table.str();
}

}  // namespace suspopt
