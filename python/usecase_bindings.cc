// suspopt.synthesize, optimize, identify and pareto (docs/python.md "Use cases"): the library's
// use cases with keyword options that mirror their commands, checked as the command line checks
// them, and results that keep their spec so that `to_json()` and `table()` write what the
// command's report and table do.
#include "python/usecase_bindings.h"

#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "core/common/error.h"
#include "core/common/input_limits.h"
#include "core/common/names.h"
#include "core/kinematics/criterion.h"
#include "problems/mechanism_synthesis.h"
#include "python/arguments.h"
#include "python/interruptible.h"
#include "solvers/solver_registry.h"
#include "usecases/identify.h"
#include "usecases/optimize.h"
#include "usecases/pareto_study.h"

namespace py = pybind11;
using namespace pybind11::literals;

namespace suspopt::python {
namespace {

struct OptimizeOutcome {
  OptimizeSpec spec;
  OptimizeResult result;
};

struct IdentifyOutcome {
  IdentifySpec spec;
  IdentifyResult result;
};

struct ParetoOutcome {
  ParetoStudySpec spec;
  ParetoReport report;
};

struct SynthesisOutcome {
  SynthesisResult result;
};

const Criterion& CriterionNamed(const std::string& name) {
  if (const Criterion* c = FindCriterion(name)) return *c;
  std::string names;
  for (const Criterion& c : CriterionRegistry::Global().All()) {
    if (!names.empty()) names += ", ";
    names += c.name;
  }
  throw InputError("unknown criterion " + Quoted(name) + " (expected one of: " + names + ")");
}

std::vector<std::pair<Criterion, double>> CriterionValues(
    const std::map<std::string, double>& values, const std::string& what) {
  std::vector<std::pair<Criterion, double>> out;
  for (const auto& [name, value] : values) {
    if (!std::isfinite(value)) throw InputError(what + " of " + Quoted(name) + " is not finite");
    out.emplace_back(CriterionNamed(name), value);
  }
  return out;
}

void RequireRange(double value, double low, double high, const std::string& what) {
  if (!(value >= low && value <= high)) {
    std::ostringstream message;
    message << what << " must be in [" << low << ", " << high << "], not " << value;
    throw InputError(message.str());
  }
}

// The options both fits share, checked as AddFitOptions checks them.
struct FitArguments {
  std::vector<std::string> solvers;
  std::string loss;
  double loss_scale;
  int max_iterations;
  int starts;
  long long seed;

  RobustLoss Loss() const {
    RequireRange(loss_scale, limits::kMinLossScale, limits::kMaxLossScale, "loss_scale");
    return {ParseRobustLossKind(loss), loss_scale};
  }
  void Check() const {
    CheckItems(solvers, "solvers", /*required=*/true);
    RequireRange(max_iterations, 1, limits::kMaxFitIterations, "max_iterations");
    RequireRange(starts, 0, limits::kMaxRandomStarts, "starts");
    RequireRange(static_cast<double>(seed), 0, 4294967295.0, "seed");
  }
};

TargetRequest TargetsOf(const std::string& targets, const std::map<std::string, double>& gradients,
                        const std::vector<std::string>& free) {
  CheckItems(free, "free", /*required=*/false);
  std::vector<std::pair<Criterion, double>> rates = CriterionValues(gradients, "the gradient");
  return {.curves_csv = CheckedPath(targets), .gradients = std::move(rates), .free = free};
}

std::shared_ptr<Mechanism> Shared(const std::optional<Mechanism>& m) {
  return m ? std::make_shared<Mechanism>(*m) : nullptr;
}

OptimizeOutcome RunOptimize(const Mechanism& mechanism, const std::vector<std::string>& solvers,
                            const std::string& targets,
                            const std::map<std::string, double>& gradients,
                            const std::vector<std::string>& free, const std::string& loss,
                            double loss_scale, int max_iterations, int starts, long long seed,
                            double min_joint_distance_mm,
                            const std::optional<std::pair<double, double>>& link_length_mm,
                            const std::map<std::string, double>& max_variation) {
  const FitArguments fit{solvers, loss, loss_scale, max_iterations, starts, seed};
  fit.Check();
  RequireRange(min_joint_distance_mm, 0.0, 1e4, "min_joint_distance_mm");
  if (link_length_mm &&
      !(link_length_mm->first > 0.0 && link_length_mm->first <= link_length_mm->second &&
        std::isfinite(link_length_mm->second))) {
    throw InputError("link_length_mm must be (min, max) with 0 < min <= max");
  }
  // Everything that may throw before the aggregate: measured, GCC 12 called std::terminate when
  // an initializer inside this designated-initializer list threw.
  const RobustLoss robust_loss = fit.Loss();
  TargetRequest request = TargetsOf(targets, gradients, free);
  std::vector<std::pair<Criterion, double>> bounds =
      CriterionValues(max_variation, "the largest variation");
  OptimizeSpec spec{.solvers = solvers,
                    .max_iterations = max_iterations,
                    .targets = std::move(request),
                    .mechanism_path = mechanism.name(),
                    .loss = robust_loss,
                    .min_joint_distance_mm = min_joint_distance_mm,
                    .link_length_mm = link_length_mm,
                    .max_variation = std::move(bounds),
                    .random_starts = starts,
                    .seed = static_cast<std::uint64_t>(seed),
                    .reference = {},
                    .on_solve = {},
                    .on_run = {}};
  OptimizeResult result = Interruptible([&] { return Optimize(mechanism, spec); });
  return {.spec = std::move(spec), .result = std::move(result)};
}

IdentifyOutcome RunIdentify(const Mechanism& mechanism, const std::string& curves,
                            const std::vector<std::string>& solvers, const std::string& loss,
                            double loss_scale, int max_iterations, int starts, long long seed) {
  const FitArguments fit{solvers, loss, loss_scale, max_iterations, starts, seed};
  fit.Check();
  const RobustLoss robust_loss = fit.Loss();
  IdentifySpec spec{.curves_csv = CheckedPath(curves),
                    .mechanism_path = mechanism.name(),
                    .solvers = solvers,
                    .loss = robust_loss,
                    .max_iterations = max_iterations,
                    .random_starts = starts,
                    .seed = static_cast<std::uint64_t>(seed)};
  IdentifyResult result = Interruptible([&] { return Identify(mechanism, spec); });
  return {.spec = std::move(spec), .result = std::move(result)};
}

SynthesisOutcome RunSynthesize(const Mechanism& mechanism, const std::string& solver_name,
                               const std::optional<std::array<double, 4>>& scale, bool guarded,
                               double max_move_mm) {
  RequireRange(max_move_mm, 1e-3, 1e4, "max_move_mm");
  const std::unique_ptr<Solver> solver = MakeSolver(solver_name);
  SynthesisOptions options;
  options.guarded = guarded;
  options.max_move_mm = max_move_mm;
  if (scale) {
    for (const double q : *scale) RequireRange(q, 0.0, 1.0, "each scale coefficient");
    options.scale = WithPaperScales(mechanism, *scale);
  }
  return Interruptible([&] { return SynthesisOutcome{Synthesize(mechanism, *solver, options)}; });
}

// pareto()'s NSGA-II and polish keywords, as `suspopt pareto` checks its options.
void CheckParetoArguments(const std::vector<std::string>& objectives, int population,
                          int generations, int polish_iterations,
                          const std::vector<double>& reference) {
  CheckItems(objectives, "objectives", /*required=*/false);
  if (population % 4 != 0) {
    throw InputError("population must be a multiple of 4, not " + std::to_string(population));
  }
  RequireRange(population, 8, 100000, "population");
  RequireRange(generations, 0, 1000000, "generations");
  RequireRange(polish_iterations, 1, limits::kMaxFitIterations, "polish_iterations");
  for (const double r : reference) RequireRange(r, 1e-300, kMaxParetoReference, "each reference");
}

ParetoOutcome RunPareto(const Mechanism& mechanism, const std::vector<std::string>& objectives,
                        const std::string& measure, int population, int generations, long long seed,
                        int threads, const std::string& polish, int polish_iterations,
                        const std::vector<double>& reference, const std::string& targets,
                        const std::map<std::string, double>& gradients,
                        const std::vector<std::string>& free) {
  if (measure != "rms" && measure != "max") {
    throw InputError("unknown measure " + Quoted(measure) + " (expected rms or max)");
  }
  RequireRange(static_cast<double>(seed), 0, 4294967295.0, "seed");
  RequireRange(threads, 1, 256, "threads");
  CheckParetoArguments(objectives, population, generations, polish_iterations, reference);
  TargetRequest request = TargetsOf(targets, gradients, free);
  ParetoStudySpec spec{
      .targets = std::move(request),
      .mechanism_path = mechanism.name(),
      .objectives = objectives,
      .measure = measure == "max" ? DeviationMeasure::kMax : DeviationMeasure::kRms,
      .population = population,
      .generations = generations,
      .seed = static_cast<std::uint64_t>(seed),
      .threads = threads,
      .polish = polish,
      .polish_iterations = polish_iterations,
      .reference = reference,
      .progress = {}};
  ParetoReport report = Interruptible([&] {
    CheckParetoObjectives(spec.objectives);
    return ParetoStudy(mechanism, spec).Run();
  });
  return {.spec = std::move(spec), .report = std::move(report)};
}

py::array_t<double> Array(const Vec3& v) {
  py::array_t<double> a(3);
  std::copy(v.data(), v.data() + 3, a.mutable_data());
  return a;
}

py::dict Estimates(const IdentifyOutcome& outcome) {
  py::dict joints;
  for (const JointEstimate& j : outcome.result.joints) {
    py::list status;
    for (const EstimateStatus s : j.status) status.append(std::string(ToString(s)));
    joints[py::str(j.id)] =
        py::dict("position"_a = Array(j.position), "standard_error"_a = Array(j.standard_error),
                 "status"_a = status);
  }
  return joints;
}

}  // namespace

void AddUseCaseBindings(py::module_& m) {
  py::class_<SynthesisOutcome>(m, "SynthesisResult",
                               "What suspopt.synthesize returns: the paper's per-joint synthesis.")
      .def_property_readonly(
          "status", [](const SynthesisOutcome& o) { return o.result.status; },
          "'converged', 'fit_failed', 'achieved_incomplete' or 'invalid_result'.")
      .def_property_readonly("converged", [](const SynthesisOutcome& o) { return o.result.ok(); })
      .def_property_readonly("message", [](const SynthesisOutcome& o) { return o.result.message; })
      .def_property_readonly(
          "mechanism",
          [](const SynthesisOutcome& o) -> std::shared_ptr<Mechanism> {
            if (o.result.status == "invalid_result") return nullptr;
            return std::make_shared<Mechanism>(o.result.synthesized);
          },
          "The synthesized mechanism, or None when it is not a valid one.")
      .def_property_readonly(
          "criteria",
          [](const SynthesisOutcome& o) {
            py::dict criteria;
            for (const CriterionOutcome& c : o.result.criteria) {
              criteria[py::str(c.name)] = py::dict(
                  "unit"_a = c.unit, "initial_max"_a = c.initial_max,
                  "imposed_max"_a = c.imposed_max, "achieved_max"_a = c.achieved_max,
                  "rms_deviation"_a = c.rms_deviation, "max_deviation"_a = c.max_deviation);
            }
            return criteria;
          },
          "Per criterion: max |variation| initial, imposed and achieved, and the achieved curve's "
          "RMS and largest deviation from the imposed one.")
      .def(
          "to_json", [](const SynthesisOutcome& o) { return ToJson(o.result).dump(2); },
          "The JSON report of `suspopt synthesize --report`.")
      .def(
          "table",
          [](const SynthesisOutcome& o) {
            std::ostringstream out;
            WriteSynthesisTable(o.result, out);
            return out.str();
          },
          "The table `suspopt synthesize` prints.");

  py::class_<ParetoOutcome>(m, "ParetoResult",
                            "What suspopt.pareto returns: the front and its hypervolume.")
      .def_property_readonly(
          "names", [](const ParetoOutcome& o) { return o.report.names; },
          "The objectives' columns: MEASURE_CRITERION ('rms_track').")
      .def_property_readonly(
          "front",
          [](const ParetoOutcome& o) {
            const auto& front = o.report.search.front;
            const std::size_t k = o.report.names.size();
            py::array_t<double> values(
                {static_cast<py::ssize_t>(front.size()), static_cast<py::ssize_t>(k)});
            auto v = values.mutable_unchecked<2>();
            for (std::size_t i = 0; i < front.size(); ++i) {
              for (std::size_t j = 0; j < k; ++j) {
                v(static_cast<py::ssize_t>(i), static_cast<py::ssize_t>(j)) =
                    front[i].objectives[j];
              }
            }
            return values;
          },
          "The front's objectives, one row per design, sorted by the first.")
      .def_property_readonly(
          "designs",
          [](const ParetoOutcome& o) {
            std::vector<std::shared_ptr<Mechanism>> designs;
            for (const MechanismDescription& d : o.report.designs) {
              designs.push_back(std::make_shared<Mechanism>(d));
            }
            return designs;
          },
          "The front's designs as mechanisms, in the rows' order.")
      .def_property_readonly("hypervolume",
                             [](const ParetoOutcome& o) { return o.report.hypervolume; })
      .def_property_readonly("reference", [](const ParetoOutcome& o) { return o.report.reference; })
      .def(
          "to_json", [](const ParetoOutcome& o) { return ToJson(o.report, o.spec).dump(2); },
          "pareto.json, as `suspopt pareto` writes it.")
      .def(
          "front_csv", [](const ParetoOutcome& o) { return FrontCsv(o.report); },
          "front.csv, as `suspopt pareto` writes it.")
      .def(
          "table", [](const ParetoOutcome& o) { return ParetoTable(o.report, o.spec); },
          "The table `suspopt pareto` prints.");

  m.def("synthesize", &RunSynthesize, "mechanism"_a, py::kw_only(), "solver"_a = "lls",
        "scale"_a = py::none(), "guarded"_a = true, "max_move_mm"_a = 200.0,
        R"(The paper's per-joint synthesis, as `suspopt synthesize`.

solver: a general solver of suspopt.solver_names() ('lls', the paper's, 'ceres', 'ipopt').
scale: (track, wheelbase, camber, toe) coefficients replacing the file's synthesis.scale.
guarded, max_move_mm: freeze the directions the fit does not determine, and bound the move.
Raises InputError for a mechanism without scale coefficients or that cannot assemble; a fit
that fails is the result's status, not an exception.)");

  m.def("pareto", &RunPareto, "mechanism"_a, py::kw_only(),
        "objectives"_a = std::vector<std::string>{}, "measure"_a = "rms", "population"_a = 64,
        "generations"_a = 100, "seed"_a = 1, "threads"_a = 1, "polish"_a = "ceres",
        "polish_iterations"_a = 200, "reference"_a = std::vector<double>{}, "targets"_a = "",
        "gradients"_a = std::map<std::string, double>{}, "free"_a = std::vector<std::string>{},
        R"(A Pareto front of the criteria's deviations, as `suspopt pareto`.

objectives: criterion names (at least two; empty: every target's). measure: 'rms' or 'max'.
population (a multiple of 4 from 8), generations, seed, threads: NSGA-II (pagmo).
polish, polish_iterations: the gradient-based polish ('none' for the NSGA-II front alone).
reference: the hypervolume's reference point (empty: the initial design's objectives).
targets, gradients, free: as for optimize.
Raises InputError for an option out of range, an unknown objective or one without a target.)");

  py::class_<OptimizeOutcome>(
      m, "OptimizeResult",
      "What suspopt.optimize returns: the best design and every solve (docs/optimisation.md).")
      .def_property_readonly(
          "status", [](const OptimizeOutcome& o) { return std::string(ToString(o.result.status)); },
          "'converged', 'no_design', 'constraints_violated' or 'not_converged'.")
      .def_property_readonly(
          "converged",
          [](const OptimizeOutcome& o) { return o.result.status == OptimizeStatus::kConverged; })
      .def_property_readonly(
          "mechanism", [](const OptimizeOutcome& o) { return Shared(o.result.result); },
          "The best design, or None when no solver returned one.")
      .def_property_readonly(
          "deviation", [](const OptimizeOutcome& o) { return o.result.deviation.total; },
          "The best design's weighted RMS deviation from the targets (in tolerances).")
      .def_property_readonly(
          "initial_deviation",
          [](const OptimizeOutcome& o) { return o.result.initial_deviation.total; })
      .def_property_readonly(
          "failure", [](const OptimizeOutcome& o) { return FailureLine(o.result, o.spec); },
          "Why the result is not a success, in one line; '' when converged.")
      .def(
          "to_json", [](const OptimizeOutcome& o) { return ToJson(o.result, o.spec).dump(2); },
          "The JSON report of `suspopt optimize --report`.")
      .def(
          "table", [](const OptimizeOutcome& o) { return OptimizeTable(o.result, o.spec); },
          "The table `suspopt optimize` prints.");

  py::class_<IdentifyOutcome>(
      m, "IdentifyResult",
      "What suspopt.identify returns: the fit and every joint coordinate's standard error.")
      .def_property_readonly(
          "status",
          [](const IdentifyOutcome& o) { return std::string(ToString(o.result.fit.status)); })
      .def_property_readonly("converged",
                             [](const IdentifyOutcome& o) {
                               return o.result.fit.status == OptimizeStatus::kConverged;
                             })
      .def_property_readonly(
          "mechanism", [](const IdentifyOutcome& o) { return Shared(o.result.fit.result); },
          "The identified design, or None when no solver returned one.")
      .def_property_readonly("joints", &Estimates,
                             "Joint id -> {'position', 'standard_error' (mm), 'status' (per "
                             "coordinate: determined, undetermined, on_envelope, held)}.")
      .def_property_readonly(
          "rank",
          [](const IdentifyOutcome& o) {
            return o.result.covariance ? o.result.covariance->rank : 0;
          },
          "The rank of the fit's Jacobian at the result (of `parameter_count`).")
      .def_property_readonly("parameter_count",
                             [](const IdentifyOutcome& o) { return o.result.parameter_count; })
      .def_property_readonly(
          "weakest_direction", [](const IdentifyOutcome& o) { return o.result.weakest_direction; },
          "The least determined direction's largest components: [('toe_link.inner.x', 1.0)].")
      .def_property_readonly("failure",
                             [](const IdentifyOutcome& o) { return FailureLine(o.result, o.spec); })
      .def(
          "to_json", [](const IdentifyOutcome& o) { return ToJson(o.result, o.spec).dump(2); },
          "The JSON report of `suspopt identify --report`.")
      .def(
          "table", [](const IdentifyOutcome& o) { return IdentifyTable(o.result, o.spec); },
          "The table `suspopt identify` prints.");

  m.def("optimize", &RunOptimize, "mechanism"_a, py::kw_only(),
        "solvers"_a = std::vector<std::string>{"ceres", "ipopt", "nlopt-slsqp"}, "targets"_a = "",
        "gradients"_a = std::map<std::string, double>{}, "free"_a = std::vector<std::string>{},
        "loss"_a = "none", "loss_scale"_a = 1.0, "max_iterations"_a = 1000, "starts"_a = 0,
        "seed"_a = 1, "min_joint_distance_mm"_a = 50.0, "link_length_mm"_a = py::none(),
        "max_variation"_a = std::map<std::string, double>{},
        R"(Optimises every chassis joint at once inside its envelope, as `suspopt optimize`.

targets: a CSV of curves (`analyze --out` columns) to follow; '': the synthesis block's.
gradients: {criterion: rate per mm of travel}, replacing that criterion's target.
free: criteria not to hold at their initial curves.
loss, loss_scale: robust loss ('none', 'huber', 'cauchy') and where it starts, in tolerances.
solvers, max_iterations, starts, seed: each solver from the design, the per-joint synthesis
    and `starts` random starts; the best kept.
min_joint_distance_mm, link_length_mm=(min, max), max_variation={criterion: bound}: the
    constraints.
Raises InputError for an option out of range, an unknown solver or criterion, or targets the
mechanism refuses; a solver that fails is a run without a design (status 'no_design').)");

  m.def("identify", &RunIdentify, "mechanism"_a, "curves"_a, py::kw_only(),
        "solvers"_a = std::vector<std::string>{"ceres"}, "loss"_a = "none", "loss_scale"_a = 1.0,
        "max_iterations"_a = 1000, "starts"_a = 0, "seed"_a = 1,
        R"(Fits the mechanism's chassis joints to measured curves, as `suspopt identify`.

curves: a CSV with `analyze --out` columns (travel_mm and any criterion columns).
loss, loss_scale, solvers, max_iterations, starts, seed: as for optimize.
The result gives every joint coordinate with its standard error, the rank and the weakest
direction. Raises InputError for curves that do not fit the mechanism ('FILE:LINE: COLUMN:').)");
}

}  // namespace suspopt::python
