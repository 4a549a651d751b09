#include "problems/axle_design_objectives.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <utility>

#include "core/opt/solver.h"
#include "problems/central_difference_problem.h"

namespace suspopt {

AxleDesignObjectives::AxleDesignObjectives(std::shared_ptr<const AxleDesignProblem> problem)
    : problem_(std::move(problem)) {
  if (problem_ == nullptr || problem_->spec().targets.size() < 2) {
    throw std::invalid_argument("AxleDesignObjectives needs a problem with two targets or more");
  }
}

int AxleDesignObjectives::objective_count() const {
  return static_cast<int>(problem_->spec().targets.size());
}

bool AxleDesignObjectives::Objectives(const double* x, double* values) const {
  const std::optional<std::vector<AxleTargetCurve>> curves =
      problem_->Curves(Eigen::Map<const Eigen::VectorXd>(x, parameter_count()));
  if (!curves) {
    std::fill(values, values + objective_count(), kInfeasibleObjective);
    return false;
  }
  const std::vector<AxleTargetDeviation> deviations = problem_->Deviations(*curves);
  for (std::size_t c = 0; c < deviations.size(); ++c) {
    values[c] = std::min(deviations[c].rms, 0.5 * kInfeasibleObjective);
  }
  return true;
}

std::optional<Eigen::VectorXd> AxleDesignObjectives::SolveScalarised(const Scalarisation& s,
                                                                     const Eigen::VectorXd& start,
                                                                     const Solver& solver,
                                                                     ScalarisedTally* tally) const {
  AxleDesignSpec spec = problem_->spec();
  std::vector<double> weights(spec.targets.size(), 1.0);
  switch (s.kind) {
    case Scalarisation::Kind::kOwnWeights:
      break;
    case Scalarisation::Kind::kWeighted:
      if (s.weights.size() != weights.size()) {
        throw std::invalid_argument("a weighted scalarisation needs one weight per objective");
      }
      weights = s.weights;
      break;
    case Scalarisation::Kind::kSingle:
      weights.assign(weights.size(), 0.0);
      weights.at(static_cast<std::size_t>(s.objective)) = 1.0;
      break;
    case Scalarisation::Kind::kEpsilonConstraint:
      return std::nullopt;
  }
  std::vector<AxleTarget> targets;
  for (std::size_t c = 0; c < spec.targets.size(); ++c) {
    if (!(weights[c] > 0.0)) continue;
    targets.push_back(spec.targets[c]);
    targets.back().weight = weights[c] / static_cast<double>(problem_->rows(c));
  }
  spec.targets = std::move(targets);
  spec.start = start;
  auto weighted = std::make_shared<const AxleDesignProblem>(problem_->initial(), std::move(spec));
  const SolverSummary summary = solver.Solve(CentralDifferenceProblem(weighted));
  ++tally->solves;
  tally->calls += summary.evaluations.problem_calls();
  if (summary.parameters.size() != parameter_count() || !summary.parameters.allFinite() ||
      !std::isfinite(summary.final_cost)) {
    return std::nullopt;
  }
  return summary.parameters;
}

}  // namespace suspopt
