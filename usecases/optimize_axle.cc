#include "usecases/optimize_axle.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <sstream>
#include <utility>

#include "core/common/error.h"
#include "core/io/text_table.h"
#include "problems/central_difference_problem.h"
#include "solvers/solver_registry.h"

namespace suspopt {
namespace {

double RmsOf(const SolverSummary& run, int rows) {
  return std::sqrt(2.0 * run.final_cost / static_cast<double>(std::max(rows, 1)));
}

std::string AxleNumber(double value, const char* format = "%.4f") {
  char text[64];
  std::snprintf(text, sizeof text, format, value);
  return text;
}

// Every line of `text` two spaces in, as the table's other lines.
std::string Indented(const std::string& text) {
  std::string out;
  std::size_t from = 0;
  while (from < text.size()) {
    const std::size_t end = text.find('\n', from);
    const std::size_t stop = end == std::string::npos ? text.size() : end + 1;
    out += "  " + text.substr(from, stop - from);
    from = stop;
  }
  return out;
}

std::string Point(const Vec3& p) {
  char text[96];
  std::snprintf(text, sizeof text, "(%.2f, %.2f, %.2f)", p.x(), p.y(), p.z());
  return text;
}

std::string AimOf(const AxleTarget& target) {
  switch (target.kind) {
    case AxleTargetKind::kValue:
      return AxleNumber(target.value, "%g");
    case AxleTargetKind::kDesign:
      return "design";
    case AxleTargetKind::kInitial:
      return "initial";
    case AxleTargetKind::kProportional:
      return (target.offset != 0.0
                  ? AxleNumber(target.offset, "%g") + (target.value < 0.0 ? "" : "+")
                  : std::string()) +
             AxleNumber(target.value, "%g") + "*" + target.of;
    case AxleTargetKind::kMeasured:
      return "measured";
  }
  return "";
}

}  // namespace

std::string_view ToString(AxleOptimizeStatus status) {
  switch (status) {
    case AxleOptimizeStatus::kConverged:
      return "converged";
    case AxleOptimizeStatus::kNoDesign:
      return "no design";
    case AxleOptimizeStatus::kNotConverged:
      return "not converged";
  }
  return "";
}

void CheckEveryTargetMoves(const std::shared_ptr<const AxleDesignProblem>& problem) {
  const CentralDifferenceProblem differenced(problem);
  const Eigen::VectorXd start = problem->start();
  Eigen::VectorXd residuals(problem->residual_count());
  Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> jacobian(
      problem->residual_count(), problem->parameter_count());
  if (!differenced.Residuals(start.data(), residuals.data(), jacobian.data())) return;
  const std::vector<std::size_t> unmoved = problem->UnmovedTargets(jacobian);
  if (unmoved.empty()) return;
  std::string groups;
  for (AxlePointGroup group : problem->spec().groups) {
    groups += (groups.empty() ? "" : ", ") + std::string(NameOf(group));
  }
  throw InputError(problem->target_name(unmoved.front()) + ": no point of the groups varied (" +
                       groups + ") moves it",
                   "target");
}

AxleOptimizeResult OptimizeAxle(AxleDesign design, const AxleOptimizeSpec& spec) {
  if (spec.free_sides) design = WithExplicitRight(std::move(design), spec.right_file);
  AxleOptimizeResult result;
  auto problem = std::make_shared<const AxleDesignProblem>(std::move(design), spec.design);
  CheckEveryTargetMoves(problem);
  result.problem = problem;
  result.identification = spec.estimate;
  const Eigen::VectorXd start = problem->start();
  result.initial_curves = *problem->Curves(start);
  result.initial_deviation = problem->Deviations(result.initial_curves);
  std::vector<double> initial(problem->residual_count());
  problem->Residuals(start.data(), initial.data(), nullptr);
  result.initial_rms =
      std::sqrt(Eigen::Map<Eigen::VectorXd>(initial.data(), initial.size()).squaredNorm() /
                std::max(problem->residual_count(), 1));

  std::vector<std::unique_ptr<Solver>> solvers;
  for (const std::string& name : spec.solvers) {
    solvers.push_back(MakeWholeMechanismSolver(name, {spec.max_iterations, spec.isolate_ipopt}));
  }
  const CentralDifferenceProblem differenced(problem);
  for (const auto& solver : solvers) {
    // BOBYQA needs no derivatives: it solves the problem itself, with its own evaluations only.
    const bool derivative_free = solver->Unsupported(*problem).empty();
    result.runs.push_back(derivative_free ? solver->Solve(*problem) : solver->Solve(differenced));
  }
  bool found = false;
  for (std::size_t k = 0; k < result.runs.size(); ++k) {
    const SolverSummary& run = result.runs[k];
    if (run.parameters.size() != problem->parameter_count() || !std::isfinite(run.final_cost)) {
      continue;
    }
    if (!found || run.final_cost < result.runs[result.best].final_cost) result.best = k;
    found = true;
  }
  if (!found) return result;
  const SolverSummary& best = result.best_run();
  result.status =
      best.converged() ? AxleOptimizeStatus::kConverged : AxleOptimizeStatus::kNotConverged;
  result.result = problem->DesignAt(best.parameters);
  result.result_curves = *problem->Curves(best.parameters);
  result.deviation = problem->Deviations(result.result_curves);
  result.result_rms = RmsOf(best, problem->residual_count());
  if (spec.estimate) result.covariance = LeastSquaresCovariance(differenced, best.parameters);
  return result;
}

std::string AxleOptimizeTable(const AxleOptimizeResult& result) {
  const AxleDesignProblem& problem = *result.problem;
  std::ostringstream out;
  out << problem.initial().left.name;
  if (result.status == AxleOptimizeStatus::kNoDesign) {
    out << ": no solver returned a design\n";
    return out.str();
  }
  const SolverSummary& best = result.best_run();
  out << (problem.spec().measured.empty() ? " optimized" : " identified") << " with " << best.solver
      << " (from the design): " << ToString(result.status) << "\n";
  out << "  sides: " << (problem.initial().mirrored() ? "mirrored" : "free") << "; varied: ";
  for (std::size_t g = 0; g < problem.spec().groups.size(); ++g) {
    out << (g == 0 ? "" : ", ") << NameOf(problem.spec().groups[g]);
  }
  out << " (" << problem.parameter_count() << " coordinates)\n";
  TextTable deviations({"target", "aim", "tolerance", "initial_rms", "result_rms", "result_max"});
  const std::vector<AxleTarget>& targets = problem.spec().targets;
  for (std::size_t t = 0; t < targets.size(); ++t) {
    deviations.AddRow(
        {problem.target_name(t), AimOf(targets[t]), AxleNumber(problem.tolerances()[t], "%g"),
         AxleNumber(result.initial_deviation[t].rms), AxleNumber(result.deviation[t].rms),
         AxleNumber(result.deviation[t].max_abs, "%.4g")});
  }
  deviations.AddRow(
      {"total", "", "", AxleNumber(result.initial_rms), AxleNumber(result.result_rms)});
  out << Indented(deviations.Aligned());
  // Every point that moved.
  TextTable points({"point", "side", "initial [mm]", "result [mm]", "moved [mm]"});
  AxleDesign initial = problem.initial();
  AxleDesign moved = *result.result;
  std::vector<Vec3> before;
  ForEachAxlePoint(initial, problem.spec().groups,
                   [&](const AxlePointRef&, Vec3& p) { before.push_back(p); });
  std::size_t i = 0;
  ForEachAxlePoint(moved, problem.spec().groups, [&](const AxlePointRef& ref, Vec3& p) {
    const Vec3& was = before[i++];
    const double distance = (p - was).norm();
    if (distance < 1e-3) return;
    points.AddRow({ref.name, std::string(NameOf(ref.side)), Point(was), Point(p),
                   AxleNumber(distance, "%.2f")});
  });
  if (points.rows() > 0) out << Indented(points.Aligned());
  if (result.covariance) {
    const ParameterCovariance& c = *result.covariance;
    out << "  estimate: residual standard deviation "
        << AxleNumber(std::sqrt(c.residual_variance), "%.4g") << " tolerances, rank " << c.rank
        << " of " << problem.parameter_count() << ", condition number "
        << AxleNumber(c.condition_number, "%.3g") << "\n";
    TextTable estimates({"coordinate", "side", "result [mm]", "std error [mm]"});
    for (int k = 0; k < problem.parameter_count(); ++k) {
      const AxleDesignCoordinate& coordinate = problem.coordinates()[k];
      estimates.AddRow({coordinate.ref.name + "." + "xyz"[coordinate.axis],
                        std::string(NameOf(coordinate.ref.side)),
                        AxleNumber(result.best_run().parameters[k], "%.3f"),
                        AxleNumber(c.standard_errors[k], "%.4g")});
    }
    out << Indented(estimates.Aligned());
  }
  return out.str();
}

std::string AxleFailureLine(const AxleOptimizeResult& result, const std::string& source) {
  if (result.status == AxleOptimizeStatus::kConverged) return {};
  if (result.status == AxleOptimizeStatus::kNoDesign) {
    std::string why;
    for (const SolverSummary& run : result.runs) {
      if (!why.empty()) why += "; ";
      why += run.solver;
      why += ": ";
      why += run.message;
    }
    return source + ": no solver returned a design (" + why + ")";
  }
  const SolverSummary& best = result.best_run();
  return source + ": the best design (" + best.solver + ") did not converge: " + best.message;
}

nlohmann::json ToJson(const AxleOptimizeResult& result) {
  const AxleDesignProblem& problem = *result.problem;
  nlohmann::json targets = nlohmann::json::array();
  for (std::size_t t = 0; t < problem.spec().targets.size(); ++t) {
    const AxleTarget& target = problem.spec().targets[t];
    nlohmann::json entry{{"target", problem.target_name(t)},
                         {"column", target.column},
                         {"aim", AimOf(target)},
                         {"tolerance", problem.tolerances()[t]},
                         {"weight", target.weight},
                         {"initial_rms", result.initial_deviation[t].rms},
                         {"initial_max", result.initial_deviation[t].max_abs},
                         {"input", result.initial_curves[t].input},
                         {"initial", result.initial_curves[t].achieved},
                         {"target", result.initial_curves[t].target}};
    if (!result.result_curves.empty()) {
      entry["result_rms"] = result.deviation[t].rms;
      entry["result_max"] = result.deviation[t].max_abs;
      entry["result"] = result.result_curves[t].achieved;
      entry["result_target"] = result.result_curves[t].target;
    }
    targets.push_back(std::move(entry));
  }
  nlohmann::json runs = nlohmann::json::array();
  for (const SolverSummary& run : result.runs) runs.push_back(ToJson(run));
  nlohmann::json coordinates = nlohmann::json::array();
  for (int i = 0; i < problem.parameter_count(); ++i) {
    const AxleDesignCoordinate& k = problem.coordinates()[i];
    nlohmann::json entry{{"point", k.ref.name},
                         {"side", NameOf(k.ref.side)},
                         {"group", NameOf(k.ref.group)},
                         {"axis", std::string(1, "xyz"[k.axis])},
                         {"initial", k.start},
                         {"lower", k.lower},
                         {"upper", k.upper}};
    if (result.result) entry["result"] = result.best_run().parameters[i];
    if (result.covariance) {
      const double e = result.covariance->standard_errors[i];
      entry["standard_error"] = std::isfinite(e) ? nlohmann::json(e) : nlohmann::json(nullptr);
    }
    coordinates.push_back(std::move(entry));
  }
  return {{"command", result.identification ? "identify" : "optimize"},
          {"axle", problem.initial().left.name},
          {"status", ToString(result.status)},
          {"sides", problem.initial().mirrored() ? "mirrored" : "free"},
          {"coordinates", std::move(coordinates)},
          {"targets", std::move(targets)},
          {"runs", std::move(runs)},
          {"best", result.status == AxleOptimizeStatus::kNoDesign ? nlohmann::json(nullptr)
                                                                  : nlohmann::json(result.best)},
          {"initial_rms", result.initial_rms},
          {"result_rms", result.status == AxleOptimizeStatus::kNoDesign
                             ? nlohmann::json(nullptr)
                             : nlohmann::json(result.result_rms)}};
}

}  // namespace suspopt
