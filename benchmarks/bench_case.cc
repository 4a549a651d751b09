#include "benchmarks/bench_case.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <string>

#include "benchmarks/number_format.h"
#include "benchmarks/suite.h"
#include "core/common/error.h"
#include "core/io/mechanism_file.h"
#include "problems/design_targets.h"
#include "problems/mechanism_synthesis.h"
#include "problems/simultaneous_mechanism_problem.h"
#include "problems/testsets/hs_problems.h"
#include "problems/testsets/large_problems.h"
#include "problems/testsets/mgh_problems.h"
#include "problems/testsets/nist_problem.h"
#include "problems/whole_mechanism_problem.h"
#include "problems/whole_mechanism_solve.h"

namespace suspopt::bench {
namespace {

// A synthesis run's record: its status, and cost, iterations and evaluations summed over its fits.
void FillFromSynthesis(const SynthesisResult& r, RunRecord& record) {
  record.status = r.status;
  record.message = r.message;
  record.cost = 0.0;
  record.iterations = 0;
  record.evaluations = 0;
  record.derivative_evaluations = 0;
  for (const FitOutcome& f : r.fits) {
    record.cost += std::isfinite(f.summary.final_cost) ? f.summary.final_cost : 0.0;
    if (f.summary.iterations < 0 || record.iterations < 0) {
      record.iterations = -1;
    } else {
      record.iterations += f.summary.iterations;
    }
    record.evaluations += f.summary.evaluations.function_evaluations();
    record.derivative_evaluations += f.summary.evaluations.derivative_evaluations();
  }
}

// A whole-mechanism result `result` of `mechanism`: its weighted RMS deviation from `targets` and
// its largest envelope violation as the record's quality; solved when `converged`, it assembles
// over the travel and every joint lies inside its envelope. A result that is no valid mechanism
// or cannot assemble has no deviation (null) and says why in the message.
void JudgeWholeResult(const Mechanism& mechanism, const std::vector<CriterionTarget>& targets,
                      const MechanismDescription& result, bool converged, RunRecord& record) {
  const Mechanism achieved(result);
  double violation = 0.0;
  for (std::size_t j = 0; j < mechanism.chassis_joints().size(); ++j) {
    violation = std::max(violation, mechanism.chassis_joints()[j].envelope.Violation(
                                        achieved.chassis_joints()[j].position));
  }
  try {
    const WeightedDeviation d = WeightedRmsDeviation(achieved, targets);
    record.quality = {{"weighted_rms_deviation", JsonNumber(d.total)},
                      {"envelope_violation_mm", JsonNumber(violation)}};
    record.solved = converged && violation <= Box::kTolerance;
  } catch (const InputError& e) {
    record.quality = {{"weighted_rms_deviation", nullptr},
                      {"envelope_violation_mm", JsonNumber(violation)}};
    record.solved = false;
    record.message += std::string(record.message.empty() ? "" : "; ") + e.what();
  }
}

std::vector<BenchCase> NistSuite(const SuiteData& data) {
  std::vector<BenchCase> cases;
  for (const std::string& name : NistDatasetNames()) {
    auto dataset =
        std::make_shared<NistDataset>(ReadNistDataset(data.nist_dir + "/" + name + ".dat"));
    for (int start = 1; start <= 2; ++start) {
      auto problem = std::make_shared<NistProblem>(*dataset, start);
      BenchCase c;
      c.suite = "nist";
      c.problem = name;
      c.start = std::to_string(start);
      DescribeProblem(*problem, c);
      c.optimum = "certified RSS " + Formatted(dataset->certified_rss, "%.10g");
      c.source = "NIST StRD nonlinear regression, certified values";
      c.unsupported = [problem](const Solver& solver) { return solver.Unsupported(*problem); };
      c.run = [problem](const Solver& solver, const SolveLimits& limits, RunRecord& record) {
        const SolverSummary s = solver.Solve(*problem, limits);
        FillFromSummary(s, record, 2.0);  // NIST's RSS is Σ r², the solvers' cost ½ Σ r²
        const double lre = LogRelativeError(s.parameters, problem->dataset().certified);
        record.quality = {{"lre", lre}};
        record.solved = lre >= 4.0;
      };
      cases.push_back(std::move(c));
    }
  }
  return cases;
}

std::vector<BenchCase> HsSuite() {
  std::vector<BenchCase> cases;
  for (const std::string& name : HsProblemNames()) {
    std::shared_ptr<HsProblem> problem = MakeHsProblem(name);
    BenchCase c;
    c.suite = "hs";
    c.problem = name;
    c.start = "x0";
    DescribeProblem(*problem, c);
    c.optimum = "f* = " + Formatted(problem->f_star(), "%.10g");
    c.source = "Hock & Schittkowski (1981), problem " + name.substr(2);
    c.unsupported = [problem](const Solver& solver) { return solver.Unsupported(*problem); };
    c.run = [problem](const Solver& solver, const SolveLimits& limits, RunRecord& record) {
      const SolverSummary s = solver.Solve(*problem, limits);
      FillFromSummary(s, record);
      const double error = std::isfinite(s.final_cost) ? HsObjectiveError(*problem, s.final_cost)
                                                       : std::numeric_limits<double>::infinity();
      record.quality = {{"f_error", JsonNumber(error)},
                        {"constraint_violation", JsonNumber(s.constraint_violation)}};
      record.solved = error <= 1e-6 && s.constraint_violation <= 1e-8;
    };
    cases.push_back(std::move(c));
  }
  return cases;
}

// The Moré–Garbow–Hillstrom functions from x₀, 10 x₀ and 100 x₀ (x₀ alone where it is 0).
// Solved when Σ r² is within 1e-4 f* + 1e-10 of the paper's minimum f* (given to six digits).
std::vector<BenchCase> MghSuite() {
  std::vector<BenchCase> cases;
  for (const std::string& name : MghProblemNames()) {
    for (double scale : {1.0, 10.0, 100.0}) {
      std::shared_ptr<MghProblem> problem = MakeMghProblem(name, scale);
      if (scale != 1.0 && problem->start().isZero()) continue;
      BenchCase c;
      c.suite = "mgh";
      c.problem = name;
      c.start = scale == 1.0 ? "x0" : (scale == 10.0 ? "10x0" : "100x0");
      DescribeProblem(*problem, c);
      c.optimum = "f* = " + Formatted(problem->f_star(), "%.6g") + " (sum of squares)";
      c.source = "More, Garbow & Hillstrom (1981), problem " + std::to_string(problem->number());
      c.unsupported = [problem](const Solver& solver) { return solver.Unsupported(*problem); };
      c.run = [problem](const Solver& solver, const SolveLimits& limits, RunRecord& record) {
        const SolverSummary s = solver.Solve(*problem, limits);
        FillFromSummary(s, record, 2.0);  // the paper's f is Σ r², the solvers' cost ½ Σ r²
        const double f = 2.0 * s.final_cost;
        const double error = std::isfinite(f) ? MghObjectiveError(*problem, f)
                                              : std::numeric_limits<double>::infinity();
        record.quality = {{"f_error", JsonNumber(error)}};
        record.solved =
            std::isfinite(f) && std::abs(f - problem->f_star()) <= 1e-4 * problem->f_star() + 1e-10;
      };
      cases.push_back(std::move(c));
    }
  }
  return cases;
}

// Every large problem at every size. Least squares: solved when ½‖r‖² ≤ 1e-8 (f* = 0), which a
// solver's convergence alone does not promise. The minimal surface, whose optimum is known by its
// first-order conditions only: solved when the solver converged; its quality the KKT error of
// the result (the projected gradient, SolverSummary::gradient_norm).
std::vector<BenchCase> LargeSuite() {
  std::vector<BenchCase> cases;
  for (const std::string& name : LargeProblemNames()) {
    for (const int n : LargeProblemSizes()) {
      std::shared_ptr<const Problem> problem = MakeLargeProblem(name, n);
      if (!problem->is_least_squares()) {
        BenchCase c = CaseFromProblem(
            problem, "large", "x0",
            [](const SolverSummary& s) {
              return nlohmann::json{{"kkt_error", JsonNumber(s.gradient_norm)}};
            },
            [](const SolverSummary& s) { return s.converged(); });
        c.optimum = "a first-order point (KKT)";
        c.source = "COPS (Dolan, More & Munson 2004), minimal surface with obstacle";
        cases.push_back(std::move(c));
        continue;
      }
      BenchCase c = CaseFromProblem(
          problem, "large", "x0",
          [](const SolverSummary& s) {
            return nlohmann::json{{"f_error", JsonNumber(std::abs(s.final_cost))}};
          },
          [](const SolverSummary& s) {
            return std::isfinite(s.final_cost) && s.final_cost <= 1e-8;
          });
      c.optimum = "f* = 0";
      c.source = name == "bratu" ? "COPS (Dolan, More & Munson 2004), Bratu, lambda = 5"
                 : name == "discrete_integral_equation"
                     ? "More, Garbow & Hillstrom (1981), problem 29, its running sums as unknowns"
                     : "More, Garbow & Hillstrom (1981), variable dimension";
      cases.push_back(std::move(c));
    }
  }
  return cases;
}

std::vector<BenchCase> SuspensionSuite(const SuiteData& data) {
  std::vector<BenchCase> cases;
  const auto add = [&](const std::string& file, const std::string& start, SynthesisOptions options,
                       double tolerance) {
    auto mechanism = std::make_shared<Mechanism>(LoadMechanism(data.examples_dir + "/" + file));
    BenchCase c;
    c.suite = "suspension";
    c.problem = mechanism->name() + (options.scale ? "/roundtrip" : "/paper_q");
    c.start = start;
    c.variables = 3 * static_cast<int>(mechanism->chassis_joints().size());
    c.source = "examples/" + file + ": per-joint synthesis (a solve per chassis joint)";
    c.optimum = options.scale ? "imposed curves met exactly" : "-";
    c.unsupported = [](const Solver&) { return std::string(); };
    c.run = [mechanism, options, tolerance](const Solver& solver, const SolveLimits& limits,
                                            RunRecord& record) {
      SynthesisOptions limited = options;
      limited.limits = limits;
      limited.limits.record_history = false;
      const SynthesisResult r = Synthesize(*mechanism, solver, limited);
      FillFromSynthesis(r, record);
      nlohmann::json rms = nlohmann::json::object();
      double worst = 0.0;
      for (const CriterionOutcome& criterion : r.criteria) {
        rms[criterion.name] = criterion.rms_deviation;
        worst = std::max(worst, criterion.max_deviation);
      }
      record.quality = {{"rms_deviation", rms}, {"max_deviation", worst}};
      record.solved = r.ok() && worst <= tolerance;
    };
    cases.push_back(std::move(c));
  };
  // The paper's case with its q: solved when every fit converges and the result assembles.
  add("paper_3link_rear.yaml", "initial", {}, std::numeric_limits<double>::infinity());
  for (const char* file :
       {"paper_3link_rear.yaml", "double_wishbone_front.yaml", "five_link_rear.yaml",
        "trailing_arm_rear.yaml", "sr_wishbone_front.yaml", "parallelogram_wishbone.yaml"}) {
    SynthesisOptions options;
    options.scale = ScaleCoefficients{1.0, 1.0, 1.0, 1.0, {}, 1.0};
    options.start_offset_mm = 20.0;
    add(file, "offset_20mm", options, 1e-6);
  }
  return cases;
}

// Per-joint synthesis against the whole-mechanism optimisation on every example with a synthesis
// block, same envelopes, same targets (TargetsFromSynthesis): "MECH/per_joint" runs the paper's
// synthesis with the solver (envelopes as its guard where the solver takes bounds), "MECH/whole"
// the whole-mechanism problem from the design. Quality: the weighted RMS deviation from the
// targets (WeightedRmsDeviation) and the largest envelope violation; solved when the solve
// converged, the result assembles over the travel and every joint lies inside its envelope.
std::vector<BenchCase> WholeSuite(const SuiteData& data) {
  std::vector<BenchCase> cases;
  for (const char* file : {"paper_3link_rear.yaml", "five_link_rear.yaml", "trailing_arm_rear.yaml",
                           "sr_wishbone_front.yaml", "mcpherson_front.yaml"}) {
    auto mechanism = std::make_shared<Mechanism>(LoadMechanism(data.examples_dir + "/" + file));
    auto targets = std::make_shared<std::vector<CriterionTarget>>(
        TargetsFromSynthesis(*mechanism, *mechanism->description().synthesis));
    // Quality of a result: its deviation and envelope violation; false when it cannot assemble.
    const auto judge = [mechanism, targets](const MechanismDescription& result, bool converged,
                                            RunRecord& record) {
      JudgeWholeResult(*mechanism, *targets, result, converged, record);
    };
    BenchCase per_joint;
    per_joint.suite = "whole";
    per_joint.problem = mechanism->name() + "/per_joint";
    per_joint.start = "initial";
    per_joint.variables = 3 * static_cast<int>(mechanism->chassis_joints().size());
    per_joint.bounds = "box";
    per_joint.source = std::string("examples/") + file + ": per-joint synthesis in the envelopes";
    per_joint.unsupported = [](const Solver&) { return std::string(); };
    per_joint.run = [mechanism, judge](const Solver& solver, const SolveLimits& limits,
                                       RunRecord& record) {
      // The synthesis block's own q (the targets' too).
      SynthesisOptions options;
      options.limits = limits;
      options.limits.record_history = false;
      const SynthesisResult r = Synthesize(*mechanism, solver, options);
      FillFromSynthesis(r, record);
      judge(r.synthesized, r.ok(), record);
    };
    cases.push_back(std::move(per_joint));

    BenchCase whole;
    whole.suite = "whole";
    whole.problem = mechanism->name() + "/whole";
    whole.start = "initial";
    auto spec = std::make_shared<WholeMechanismSpec>();
    spec->targets = *targets;
    auto problem = std::make_shared<WholeMechanismProblem>(*mechanism, *spec);
    DescribeProblem(*problem, whole);
    whole.source = std::string("examples/") + file + ": all chassis joints at once";
    whole.unsupported = [problem](const Solver& solver) { return solver.Unsupported(*problem); };
    whole.run = [problem, judge](const Solver& solver, const SolveLimits& limits,
                                 RunRecord& record) {
      const SolverSummary s = solver.Solve(*problem, limits);
      FillFromSummary(s, record);
      if (s.parameters.size() != problem->parameter_count()) {
        record.solved = false;
        return;
      }
      judge(problem->DescriptionAt(s.parameters.data()), s.converged(), record);
    };
    cases.push_back(std::move(whole));
  }
  return cases;
}

// A staged solve's record: the last stage's status, message and result, iterations and
// evaluations summed over the stages.
void FillFromStages(const WholeMechanismSolve& solve, RunRecord& record) {
  FillFromSummary(solve.final(), record);
  record.initial_cost = solve.stages.front().initial_cost;
  record.iterations = 0;
  record.evaluations = 0;
  record.derivative_evaluations = 0;
  for (const SolverSummary& stage : solve.stages) {
    record.iterations += stage.iterations;
    record.evaluations += stage.evaluations.function_evaluations();
    record.derivative_evaluations += stage.evaluations.derivative_evaluations();
  }
}

// The whole-mechanism problem at scale, nested against simultaneous: every example of the whole
// suite on its 161 positions, every criterion it has (the synthesis block's scaled, the others
// held at their initial curves). "MECH/nested" solves WholeMechanismProblem (a sweep per
// evaluation, a dense Jacobian of 7 to 15 columns), "MECH/simultaneous" the simultaneous
// formulation in stages with the sparse Jacobian (some 1 290 unknowns, 1 924 to 2 407
// residuals), and "MECH/simultaneous_dense" the same with the sparsity hidden. Quality as the
// whole suite's, and for the simultaneous runs how far their poses are from assembling their
// joints.
std::vector<BenchCase> SimultaneousSuite(const SuiteData& data) {
  std::vector<BenchCase> cases;
  for (const char* file : {"paper_3link_rear.yaml", "five_link_rear.yaml", "trailing_arm_rear.yaml",
                           "sr_wishbone_front.yaml", "mcpherson_front.yaml"}) {
    auto mechanism = std::make_shared<Mechanism>(LoadMechanism(data.examples_dir + "/" + file));
    std::vector<Criterion> criteria;
    for (const Criterion& c : CriterionRegistry::Global().All()) {
      if (WhyNotApplicable(*mechanism, *FindChannel(c.channel)).empty()) criteria.push_back(c);
    }
    auto spec = std::make_shared<WholeMechanismSpec>();
    spec->targets =
        ReplaceTargets(HeldTargets(*mechanism, criteria),
                       TargetsFromSynthesis(*mechanism, *mechanism->description().synthesis));
    // Joints that a solve left (none when it returned no usable parameters).
    const auto judge = [mechanism, spec](const std::vector<Vec3>& joints, bool converged,
                                         RunRecord& record) {
      if (joints.empty()) {
        record.solved = false;
        return;
      }
      JudgeWholeResult(*mechanism, spec->targets, WithChassisJoints(*mechanism, joints), converged,
                       record);
    };
    auto nested = std::make_shared<WholeMechanismProblem>(*mechanism, *spec);
    BenchCase n;
    n.suite = "simultaneous";
    n.problem = mechanism->name() + "/nested";
    n.start = "initial";
    DescribeProblem(*nested, n);
    n.source = std::string("examples/") + file + ": a sweep per evaluation";
    n.unsupported = [nested](const Solver& solver) { return solver.Unsupported(*nested); };
    n.run = [nested, judge](const Solver& solver, const SolveLimits& limits, RunRecord& record) {
      const SolverSummary s = solver.Solve(*nested, limits);
      FillFromSummary(s, record);
      const bool usable = s.parameters.size() == nested->parameter_count();
      judge(usable ? nested->Joints(s.parameters.data()) : std::vector<Vec3>{}, s.converged(),
            record);
    };
    cases.push_back(std::move(n));
    auto simultaneous = std::make_shared<SimultaneousMechanismProblem>(*mechanism, *spec);
    for (const bool dense : {false, true}) {
      BenchCase c;
      c.suite = "simultaneous";
      c.problem = mechanism->name() + (dense ? "/simultaneous_dense" : "/simultaneous");
      c.start = "initial";
      DescribeProblem(*simultaneous, c);
      c.source = std::string("examples/") + file + ": poses as unknowns, in stages, " +
                 (dense ? "dense" : "sparse") + " Jacobian";
      c.unsupported = [simultaneous](const Solver& solver) {
        return solver.Unsupported(*simultaneous);
      };
      c.run = [mechanism, spec, simultaneous, judge, dense](
                  const Solver& solver, const SolveLimits& limits, RunRecord& record) {
        const WholeMechanismSolve solve =
            SolveSimultaneous(*mechanism, *spec, solver, {.dense = dense, .limits = limits});
        FillFromStages(solve, record);
        judge(solve.joints, solve.final().converged(), record);
        // The poses' error depends on the parameters alone, not on the stage's tolerance.
        const bool usable = solve.final().parameters.size() == simultaneous->parameter_count();
        record.quality["position_error_mm"] =
            JsonNumber(usable ? simultaneous->MaxPositionError(solve.final().parameters.data())
                              : std::numeric_limits<double>::infinity());
      };
      cases.push_back(std::move(c));
    }
  }
  return cases;
}

}  // namespace

void DescribeProblem(const Problem& problem, BenchCase& c) {
  c.variables = problem.parameter_count();
  c.residuals = problem.residual_count();
  c.constraints = problem.constraint_count();
  const Eigen::VectorXd lower = problem.lower_bounds(), upper = problem.upper_bounds();
  const bool any_lower = lower.array().isFinite().any(), any_upper = upper.array().isFinite().any();
  const bool all_box = lower.array().isFinite().all() && upper.array().isFinite().all();
  c.bounds = all_box                  ? "box"
             : any_lower && any_upper ? "mixed"
             : any_lower              ? "lower"
             : any_upper              ? "upper"
                                      : "none";
}

// The whole suite's quality cell: the mean weighted RMS deviation of the per-joint and of the
// whole-mechanism results apart (the suite pits one against the other).
std::string SummarizeWhole(const std::vector<const RunRecord*>& runs) {
  double per_joint_sum = 0.0, whole_sum = 0.0;
  int per_joint_count = 0, whole_count = 0;
  for (const RunRecord* r : runs) {
    const nlohmann::json& d = r->quality.value("weighted_rms_deviation", nlohmann::json());
    if (!d.is_number() || !std::isfinite(d.get<double>())) continue;
    const bool whole = r->problem.ends_with("/whole");
    (whole ? whole_sum : per_joint_sum) += d.get<double>();
    ++(whole ? whole_count : per_joint_count);
  }
  const auto mean = [](double sum, int count) {
    return count > 0 ? Formatted(sum / count, "%.4f") : std::string("-");
  };
  return "mean weighted RMS deviation: per-joint " + mean(per_joint_sum, per_joint_count) +
         ", whole " + mean(whole_sum, whole_count);
}

namespace {

// The whole-mechanism suites' measure: the result's weighted RMS deviation from the targets.
QualityMeasure WeightedDeviationMeasure() {
  return {.key = "weighted_rms_deviation",
          .factor = 1.001,
          .floor = 1e-9,
          .label = "weighted RMS deviation",
          .format = "%.4f"};
}

}  // namespace

void RegisterBuiltinSuites(SuiteRegistry& registry) {
  using Better = QualityMeasure::Better;
  using Summary = QualityMeasure::Summary;
  registry.Add({.name = "nist",
                .description = "NIST StRD nonlinear regression: 27 datasets from 2 starts",
                .solved_when = "LRE ≥ 4",
                .quality = {{.key = "lre",
                             .better = Better::kHigher,
                             .floor = 0.5,
                             .summary = Summary::kMean,
                             .label = "mean LRE",
                             .format = "%.2f"}},
                .make = NistSuite});
  registry.Add({.name = "hs",
                .description = "Hock-Schittkowski: 42 constrained problems",
                .solved_when = "|f − f*| ≤ 1e-6 (relative, absolute where f* = 0) and constraint "
                               "violation ≤ 1e-8",
                .quality = {CostErrorMeasure(),
                            {.key = "constraint_violation",
                             .factor = 10.0,
                             .floor = 1e-9,
                             .label = "max violation",
                             .format = "%.1e"}},
                .make = [](const SuiteData&) { return HsSuite(); }});
  // The median: the worst is a diverged run's, which says nothing about the solver.
  registry.Add({.name = "mgh",
                .description = "More-Garbow-Hillstrom: 35 least-squares functions from 3 starts",
                .solved_when = "|Σr² − f*| ≤ 1e-4 f* + 1e-10",
                .quality = {{.key = "f_error",
                             .factor = 10.0,
                             .floor = 1e-9,
                             .summary = Summary::kMedian,
                             .label = "median |f − f*| / max(1, f*)",
                             .format = "%.1e"}},
                .make = [](const SuiteData&) { return MghSuite(); }});
  registry.Add(
      {.name = "large",
       .description = "sparse problems at 10^2 to 10^5 unknowns (MGH's scalable functions, "
                      "COPS' Bratu and minimal surface); not in all",
       .solved_when = "½‖r‖² ≤ 1e-8 (least squares), the solver converged (the minimal surface)",
       .quality =
           {{.key = "f_error", .factor = 10.0, .floor = 1e-9, .label = "max f", .format = "%.1e"},
            {.key = "kkt_error",
             .factor = 10.0,
             .floor = 1e-9,
             .label = "max KKT error",
             .format = "%.1e"}},
       .make = [](const SuiteData&) { return LargeSuite(); }});
  registry.Add({.name = "suspension",
                .description = "per-joint synthesis of the examples (the paper's q, round trips)",
                .solved_when = "every fit converged, the result assembles over the travel and "
                               "(round trips) the achieved curves match the imposed ones within "
                               "1e-6 mm / 1e-6°",
                .quality = {{.key = "max_deviation",
                             .factor = 1.001,
                             .floor = 1e-9,
                             .label = "max deviation",
                             .format = "%.2e"}},
                .make = SuspensionSuite});
  registry.Add({.name = "whole",
                .description = "per-joint synthesis against the whole-mechanism optimisation",
                .solved_when = "the solve converged, the result assembles and every joint lies "
                               "inside its envelope (compare weighted_rms_deviation)",
                .quality = {WeightedDeviationMeasure()},
                .make = WholeSuite,
                .summarize = SummarizeWhole});
  registry.Add({.name = "simultaneous",
                .description = "the whole-mechanism problem at 161 positions, every criterion: "
                               "nested against simultaneous (sparse and dense); not in all",
                .solved_when = "as whole's (compare weighted_rms_deviation and, for the "
                               "simultaneous runs, position_error_mm)",
                .quality = {WeightedDeviationMeasure()},
                .make = SimultaneousSuite});
  // Not "whole": its global-method runs (ISRES, CRS2 on 160 000 evaluations of a sweep each)
  // take minutes; it runs on its own.
  registry.Add({.name = "all",
                .description = "nist, hs, mgh and suspension",
                .quality = {},
                .make = {},
                .members = {"nist", "hs", "mgh", "suspension"}});
}

}  // namespace suspopt::bench
