#include "usecases/identify.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <nlohmann/json.hpp>
#include <sstream>

#include "problems/whole_mechanism_problem.h"

namespace suspopt {
namespace {

constexpr char kAxes[] = "xyz";

// A coordinate on its envelope's face, to the tolerance of a bound met (Box::kTolerance).
bool OnEnvelope(const Box& box, const Vec3& p, int axis) {
  return std::abs(p(axis) - box.min(axis)) <= Box::kTolerance ||
         std::abs(p(axis) - box.max(axis)) <= Box::kTolerance;
}

// The estimate of every chassis joint from the covariance of the fit's parameters.
void EstimateJoints(const Mechanism& initial, const Mechanism& fitted,
                    const WholeMechanismProblem& problem, IdentifyResult* result) {
  for (std::size_t j = 0; j < fitted.chassis_joints().size(); ++j) {
    const ChassisJointInfo& info = fitted.chassis_joints()[j];
    result->joints.push_back(
        {.id = info.id,
         .position = info.position,
         .standard_error = Vec3::Zero(),
         .status = {EstimateStatus::kHeld, EstimateStatus::kHeld, EstimateStatus::kHeld}});
  }
  const auto& coordinates = problem.coordinates();
  for (std::size_t k = 0; k < coordinates.size(); ++k) {
    const auto [joint, axis] = coordinates[k];
    JointEstimate& estimate = result->joints[static_cast<std::size_t>(joint)];
    const double error = result->covariance->standard_errors(static_cast<Eigen::Index>(k));
    estimate.standard_error(axis) = error;
    const Box& envelope = initial.chassis_joints()[static_cast<std::size_t>(joint)].envelope;
    estimate.status[static_cast<std::size_t>(axis)] =
        !std::isfinite(error)                           ? EstimateStatus::kUndetermined
        : OnEnvelope(envelope, estimate.position, axis) ? EstimateStatus::kOnEnvelope
                                                        : EstimateStatus::kDetermined;
  }
  const Eigen::VectorXd& weakest = result->covariance->weakest_direction;
  for (std::size_t k = 0; k < coordinates.size(); ++k) {
    const double share = weakest(static_cast<Eigen::Index>(k));
    if (std::abs(share) < 0.1) continue;
    result->weakest_direction.emplace_back(
        result->joints[static_cast<std::size_t>(coordinates[k].joint)].id + "." +
            kAxes[coordinates[k].axis],
        share);
  }
  std::sort(result->weakest_direction.begin(), result->weakest_direction.end(),
            [](const auto& a, const auto& b) { return std::abs(a.second) > std::abs(b.second); });
}

// "0.123" or "(held)", "(undetermined)": one coordinate's standard error for the table.
std::string ErrorText(const JointEstimate& estimate, int axis) {
  char text[48];
  switch (estimate.status[static_cast<std::size_t>(axis)]) {
    case EstimateStatus::kHeld:
      return "held";
    case EstimateStatus::kUndetermined:
      return "undetermined";
    case EstimateStatus::kOnEnvelope:
      std::snprintf(text, sizeof text, "%.3g envelope", estimate.standard_error(axis));
      return text;
    case EstimateStatus::kDetermined:
      break;
  }
  std::snprintf(text, sizeof text, "%.3g", estimate.standard_error(axis));
  return text;
}

}  // namespace

OptimizeSpec IdentifySpec::AsOptimizeSpec() const {
  return {.solvers = solvers,
          .max_iterations = max_iterations,
          .targets = {.curves_csv = curves_csv, .hold_untargeted = false},
          .mechanism_path = mechanism_path,
          .loss = loss,
          .min_joint_distance_mm = 0.0,
          .random_starts = random_starts,
          .seed = seed,
          .reference = reference,
          .on_solve = on_solve,
          .on_run = on_run,
          .isolate_ipopt = isolate_ipopt};
}

std::string_view ToString(EstimateStatus status) {
  switch (status) {
    case EstimateStatus::kDetermined:
      return "determined";
    case EstimateStatus::kUndetermined:
      return "undetermined";
    case EstimateStatus::kOnEnvelope:
      return "on_envelope";
    case EstimateStatus::kHeld:
      return "held";
  }
  return "held";
}

IdentifyResult Identify(const Mechanism& mechanism, const IdentifySpec& spec) {
  IdentifyResult result{.fit = Optimize(mechanism, spec.AsOptimizeSpec())};
  if (!result.fit.result) return result;
  // The problem of the last stage, at the fitted joints, without bounds: the covariance is that
  // of the fit's own residuals, the robust loss applied.
  const WholeMechanismProblem problem(result.fit.initial.mechanism,
                                      {.targets = result.fit.targets.targets,
                                       .start = result.fit.best_run().solve.joints,
                                       .bounded = false,
                                       .loss = spec.loss});
  result.residual_count = problem.residual_count();
  result.parameter_count = problem.parameter_count();
  result.covariance = LeastSquaresCovariance(problem, problem.start());
  if (result.covariance) {
    EstimateJoints(result.fit.initial.mechanism, *result.fit.result, problem, &result);
  }
  return result;
}

nlohmann::json ToJson(const IdentifyResult& result, const IdentifySpec& spec) {
  nlohmann::json report = ToJson(result.fit, spec.AsOptimizeSpec());
  report["command"] = "identify";
  if (!result.covariance) {
    report["identification"] = nullptr;
    return report;
  }
  const ParameterCovariance& covariance = *result.covariance;
  const auto finite_or_null = [](double value) {
    return std::isfinite(value) ? nlohmann::json(value) : nlohmann::json(nullptr);
  };
  nlohmann::json joints = nlohmann::json::array();
  for (const JointEstimate& estimate : result.joints) {
    nlohmann::json coordinates = nlohmann::json::object();
    for (int axis = 0; axis < 3; ++axis) {
      coordinates[std::string(1, kAxes[axis])] = {
          {"value_mm", estimate.position(axis)},
          {"standard_error_mm", finite_or_null(estimate.standard_error(axis))},
          {"status", ToString(estimate.status[static_cast<std::size_t>(axis)])}};
    }
    joints.push_back({{"id", estimate.id}, {"coordinates", coordinates}});
  }
  nlohmann::json weakest = nlohmann::json::object();
  for (const auto& [coordinate, share] : result.weakest_direction) weakest[coordinate] = share;
  report["identification"] = {
      {"residuals", result.residual_count},
      {"parameters", result.parameter_count},
      {"degrees_of_freedom", covariance.degrees_of_freedom},
      {"residual_standard_deviation", std::sqrt(covariance.residual_variance)},
      {"rank", covariance.rank},
      {"condition_number", finite_or_null(covariance.condition_number)},
      {"weakest_direction", weakest},
      {"joints", joints}};
  return report;
}

std::string IdentifyTable(const IdentifyResult& result, const IdentifySpec& spec) {
  const OptimizeResult& fit = result.fit;
  const OptimizeRun& best = fit.best_run();
  std::ostringstream table;
  char line[256];
  table << fit.initial.mechanism.name() << " identified from " << spec.curves_csv << " with "
        << best.solver << " (from the " << best.start
        << " start): " << ToString(best.solve.final().status) << "\n";
  table << "  loss: " << ToString(spec.loss.kind);
  if (spec.loss.kind != RobustLoss::Kind::kNone) table << " (scale " << spec.loss.scale << ")";
  table << "; envelopes: " << fit.initial.source() << "\n";
  const bool with_reference = !spec.reference.empty();
  std::snprintf(line, sizeof line, "  %-14s %13s %13s%s\n", "curve", "residual_rms", "residual_max",
                with_reference ? "       ref_max" : "");
  table << line;
  const std::vector<CriterionTarget>& targets = fit.targets.targets;
  for (std::size_t c = 0; c < targets.size(); ++c) {
    const Criterion& criterion = targets[c].criterion;
    const std::string unit(criterion.unit);
    char rms[32], max[32], reference[32] = "";
    // The deviation's RMS is in tolerances (a curve's weight is 1).
    std::snprintf(rms, sizeof rms, "%.3g %s", fit.deviation.per_criterion[c] * criterion.tolerance,
                  unit.c_str());
    std::snprintf(max, sizeof max, "%.3g %s", fit.deviation.max_abs[c], unit.c_str());
    if (fit.reference_max[c]) {
      std::snprintf(reference, sizeof reference, "%.3g %s", *fit.reference_max[c], unit.c_str());
    }
    std::snprintf(line, sizeof line, "  %-14s %13s %13s %14s", std::string(criterion.name).c_str(),
                  rms, max, reference);
    std::string row = line;
    table << row.erase(row.find_last_not_of(' ') + 1) << "\n";
  }
  if (!result.covariance) {
    table << "  no covariance: the fitted design's residuals cannot be evaluated\n";
    return table.str();
  }
  const ParameterCovariance& covariance = *result.covariance;
  std::snprintf(line, sizeof line,
                "  fit: %d residuals, %d parameters; residual scale s = %.3g tolerance (after the "
                "loss)\n  determined: rank %d of %d, condition number %.3g; worst:",
                result.residual_count, result.parameter_count,
                std::sqrt(covariance.residual_variance), covariance.rank, result.parameter_count,
                covariance.condition_number);
  table << line;
  for (const auto& [coordinate, share] : result.weakest_direction) {
    std::snprintf(line, sizeof line, " %+.2f %s", share, coordinate.c_str());
    table << line;
  }
  table << "\n";
  std::snprintf(line, sizeof line, "  %-20s %10s %14s %10s %14s %10s %14s\n", "joint", "x [mm]",
                "sd [mm]", "y [mm]", "sd [mm]", "z [mm]", "sd [mm]");
  table << line;
  for (const JointEstimate& estimate : result.joints) {
    std::snprintf(line, sizeof line, "  %-20s %10.3f %14s %10.3f %14s %10.3f %14s\n",
                  estimate.id.c_str(), estimate.position.x(), ErrorText(estimate, 0).c_str(),
                  estimate.position.y(), ErrorText(estimate, 1).c_str(), estimate.position.z(),
                  ErrorText(estimate, 2).c_str());
    table << line;
  }
  return table.str();
}

std::string FailureLine(const IdentifyResult& result, const IdentifySpec& spec) {
  return FailureLine(result.fit, spec.AsOptimizeSpec());
}

}  // namespace suspopt
