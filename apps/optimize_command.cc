#include "apps/optimize_command.h"

#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "apps/exit_codes.h"
#include "apps/option_checks.h"
#include "core/error.h"
#include "core/mechanism_file.h"
#include "core/output_file.h"
#include "problems/mechanism_synthesis.h"
#include "problems/whole_mechanism_problem.h"
#include "solvers/ceres_solver.h"
#include "solvers/ipopt_solver.h"
#include "solvers/isolated_solver.h"
#include "solvers/solver_factory.h"

namespace suspopt::cli {
namespace {

struct OptimizeOptions {
  std::string mechanism;
  std::vector<std::string> solvers = {"ceres", "ipopt"};
  std::string out;
  std::string report;
  int max_iterations = 200;
  bool quiet = false;
};

// The whole-mechanism configurations: tolerances for a problem whose residuals are deviations in
// units of 1 mm / 0.1° (1e-10 relative is far below what changes a design).
std::unique_ptr<Solver> MakeWholeSolver(const std::string& name, int max_iterations) {
  if (name == "ceres") {
    CeresOptions options;
    options.max_iterations = max_iterations;
    options.function_tolerance = 1e-10;
    options.gradient_tolerance = 1e-10;
    options.parameter_tolerance = 1e-10;
    return std::make_unique<CeresSolver>(options);
  }
  if (name == "ipopt") {
    IpoptOptions options;
    options.max_iterations = max_iterations;
    options.tolerance = 1e-8;
    return std::make_unique<IsolatedSolver>(std::make_unique<IpoptSolver>(options));
  }
  throw UsageError("optimize: unknown solver '" + name + "' (expected ceres or ipopt)");
}

struct Candidate {
  std::string start;  // "design" or "per-joint"
  SolverSummary summary;
};

int RunOptimize(const OptimizeOptions& options) {
  {
    std::vector<std::string> outputs;
    for (const std::string& path : {options.out, options.report}) {
      if (!path.empty()) outputs.push_back(path);
    }
    CheckOutputPaths({options.mechanism}, outputs);
  }
  std::vector<std::unique_ptr<Solver>> solvers;
  for (const std::string& name : options.solvers) {
    solvers.push_back(MakeWholeSolver(name, options.max_iterations));
  }
  const Mechanism mechanism = LoadMechanism(options.mechanism);
  const auto& synthesis = mechanism.description().synthesis;
  if (!synthesis) {
    throw InputError(options.mechanism +
                     ": no synthesis block: the scale coefficients and envelopes are needed");
  }
  const std::vector<CriterionTarget> targets = TargetsFromSynthesis(mechanism, *synthesis);

  // Starts: the design, and the per-joint synthesis (Ipopt, envelopes enforced) projected into
  // the envelopes.
  std::vector<std::pair<std::string, std::vector<Vec3>>> starts;
  std::optional<WeightedDeviation> per_joint_deviation;
  {
    std::vector<Vec3> design;
    for (const ChassisJointInfo& j : mechanism.chassis_joints()) design.push_back(j.position);
    starts.emplace_back("design", design);
    // The per-joint start imposes what it can: the paper's four and caster.
    SynthesisOptions per_joint_options;
    per_joint_options.scale = ScaleCoefficients{
        synthesis->q_track, synthesis->q_wheelbase, synthesis->q_camber, synthesis->q_toe, {}, 1.0};
    for (const auto& [name, value] : synthesis->steering_scales) {
      if (name == "caster") {
        per_joint_options.scale->steering = name;
        per_joint_options.scale->q_steering = value;
      }
    }
    const SynthesisResult per_joint =
        Synthesize(mechanism, *MakeSolver("ipopt"), per_joint_options);
    try {
      per_joint_deviation = WeightedRmsDeviation(Mechanism(per_joint.synthesized), targets);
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
  const WeightedDeviation initial = WeightedRmsDeviation(mechanism, targets);

  std::optional<Candidate> best;
  std::optional<WholeMechanismProblem> best_problem;
  std::vector<Candidate> runs;
  for (const auto& solver : solvers) {
    for (const auto& [start_name, start] : starts) {
      WholeMechanismSpec spec;
      spec.targets = targets;
      spec.start = start;
      const WholeMechanismProblem problem(mechanism, spec);
      Candidate candidate{start_name, solver->Solve(problem)};
      if (!options.quiet) {
        std::cerr << "suspopt optimize: " << solver->name() << " from the " << start_name
                  << " start: " << candidate.summary.BriefReport() << "\n";
      }
      const bool usable = candidate.summary.parameters.size() == problem.parameter_count() &&
                          std::isfinite(candidate.summary.final_cost);
      if (usable && (!best || candidate.summary.final_cost < best->summary.final_cost)) {
        best = candidate;
        best_problem.emplace(mechanism, spec);
      }
      runs.push_back(std::move(candidate));
    }
  }
  if (!best) {
    std::cerr << "suspopt optimize: " << options.mechanism << ": no solver found a design\n";
    return kSolverFailure;
  }
  const MechanismDescription result = best_problem->DescriptionAt(best->summary.parameters.data());
  const Mechanism optimized(result);
  const WeightedDeviation achieved = WeightedRmsDeviation(optimized, targets);

  nlohmann::json criteria = nlohmann::json::object();
  char line[256];
  std::ostringstream table;
  table << mechanism.name() << " optimized with " << best->summary.solver << " (from the "
        << best->start << " start): " << ToString(best->summary.status) << "\n";
  std::snprintf(line, sizeof line, "  %-10s %4s %11s %11s %11s\n", "criterion", "unit",
                "initial_dev", "per_joint", "result_dev");
  table << line;
  for (std::size_t c = 0; c < targets.size(); ++c) {
    const std::string name(targets[c].criterion.name);
    criteria[name] = {{"unit", std::string(targets[c].criterion.unit)},
                      {"tolerance", targets[c].criterion.tolerance},
                      {"initial_weighted_rms_deviation", initial.per_criterion[c]},
                      {"per_joint_weighted_rms_deviation",
                       per_joint_deviation ? nlohmann::json(per_joint_deviation->per_criterion[c])
                                           : nlohmann::json(nullptr)},
                      {"weighted_rms_deviation", achieved.per_criterion[c]}};
    std::snprintf(line, sizeof line, "  %-10s %4s %11.4f %11.4f %11.4f\n", name.c_str(),
                  std::string(targets[c].criterion.unit).c_str(), initial.per_criterion[c],
                  per_joint_deviation ? per_joint_deviation->per_criterion[c] : NAN,
                  achieved.per_criterion[c]);
    table << line;
  }
  std::snprintf(line, sizeof line, "  %-10s %4s %11.4f %11.4f %11.4f\n", "total", "", initial.total,
                per_joint_deviation ? per_joint_deviation->total : NAN, achieved.total);
  table << line;
  nlohmann::json joints = nlohmann::json::array();
  std::snprintf(line, sizeof line, "  %-20s %28s %28s %8s %7s\n", "joint", "initial", "result",
                "moved", "inside");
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
    std::snprintf(line, sizeof line, "  %-20s %28s %28s %8.2f %7s\n", info.id.c_str(), from, to,
                  (b - a).norm(), violation <= Box::kTolerance ? "yes" : "NO");
    table << line;
  }
  nlohmann::json run_records = nlohmann::json::array();
  for (const Candidate& c : runs)
    run_records.push_back({{"start", c.start}, {"summary", ToJson(c.summary)}});
  const nlohmann::json report = {
      {"mechanism", mechanism.name()},
      {"solver", best->summary.solver},
      {"start", best->start},
      {"status", ToString(best->summary.status)},
      {"criteria", criteria},
      {"weighted_rms_deviation", achieved.total},
      {"initial_weighted_rms_deviation", initial.total},
      {"per_joint_weighted_rms_deviation",
       per_joint_deviation ? nlohmann::json(per_joint_deviation->total) : nlohmann::json(nullptr)},
      {"joints", joints},
      {"solver_summary", ToJson(best->summary)},
      {"runs", run_records}};
  if (!options.report.empty()) WriteOutputFile(options.report, report.dump(1) + "\n");
  if (!options.out.empty()) {
    std::ostringstream file;
    WriteMechanismFile(result, file, "optimized by suspopt optimize with " + best->summary.solver);
    WriteOutputFile(options.out, file.str());
  }
  if (!options.quiet) std::cout << table.str();
  return best->summary.converged() ? kSuccess : kSolverFailure;
}

}  // namespace

void AddOptimizeCommand(CLI::App& app, std::function<int()>* run) {
  auto options = std::make_shared<OptimizeOptions>();
  CLI::App* cmd = app.add_subcommand(
      "optimize",
      "Whole-mechanism optimisation: all chassis joints at once, inside their envelopes, towards "
      "the scaled targets of the synthesis block (weighted by 1 mm and 0.1 deg)");
  cmd->add_option("mechanism", options->mechanism, "Mechanism file (YAML) with a synthesis block")
      ->required();
  cmd->add_option("--solver", options->solvers, "Solvers, comma-separated: ceres, ipopt")
      ->delimiter(',')
      ->check(CLI::IsMember({"ceres", "ipopt"}))
      ->capture_default_str();
  cmd->add_option("--out", options->out, "Write the optimized mechanism file");
  cmd->add_option("--report", options->report, "Write the JSON report");
  cmd->add_option("--max-iterations", options->max_iterations, "Iteration limit per solve")
      ->check(CLI::Range(1, 100000))
      ->capture_default_str();
  cmd->add_flag("--quiet", options->quiet, "Print nothing but errors");
  cmd->callback([options, run] { *run = [options] { return RunOptimize(*options); }; });
}

}  // namespace suspopt::cli
