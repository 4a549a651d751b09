#include "problems/design_objectives.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <utility>

#include "core/common/error.h"
#include "core/common/input_limits.h"
#include "core/opt/solver.h"
#include "problems/rms_bounded_problem.h"
#include "problems/whole_mechanism_solve.h"

namespace suspopt {

std::string_view ToString(DeviationMeasure measure) {
  return measure == DeviationMeasure::kRms ? "rms" : "max";
}

WholeMechanismSpec DesignObjectives::Unconstrained(WholeMechanismSpec spec) {
  if (spec.targets.empty()) throw InputError("a multi-objective study needs at least one target");
  spec.with_constraints = false;
  spec.loss = RobustLoss{};
  spec.bounded = true;
  for (CriterionTarget& t : spec.targets) t.weight = 1.0;
  return spec;
}

DesignObjectives::DesignObjectives(const Mechanism& mechanism, WholeMechanismSpec spec,
                                   DeviationMeasure measure)
    : problem_(mechanism, Unconstrained(std::move(spec))), measure_(measure) {
  lower_ = problem_.lower_bounds();
  upper_ = problem_.upper_bounds();
  WholeMechanismSpec at_design = this->spec();
  at_design.start.clear();
  const Eigen::VectorXd design = WholeMechanismProblem(mechanism, at_design).start();
  for (Eigen::Index k = 0; k < lower_.size(); ++k) {
    if (!std::isfinite(lower_(k))) lower_(k) = design(k) - limits::kDefaultEnvelopeHalfWidthMm;
    if (!std::isfinite(upper_(k))) upper_(k) = design(k) + limits::kDefaultEnvelopeHalfWidthMm;
  }
}

std::vector<std::string> DesignObjectives::names() const {
  std::vector<std::string> names;
  for (const CriterionTarget& t : targets()) {
    names.push_back(std::string(ToString(measure_)) + "_" + std::string(t.criterion.name));
  }
  return names;
}

Eigen::VectorXd DesignObjectives::Parameters(const std::vector<Vec3>& joints) const {
  WholeMechanismSpec at = spec();
  at.start = joints;
  at.bounded = false;  // joints outside the envelopes still have parameters
  return WholeMechanismProblem(mechanism(), at).start();
}

bool DesignObjectives::Objective(const double* x, double* value, double* /*gradient*/) const {
  return objective_count() == 1 && Objectives(x, value);
}

double DesignObjectives::objective_scale(int c) const {
  return measure_ == DeviationMeasure::kRms
             ? 1.0
             : targets()[static_cast<std::size_t>(c)].criterion.tolerance;
}

std::optional<Eigen::VectorXd> DesignObjectives::SolveScalarised(const Scalarisation& s,
                                                                 const Eigen::VectorXd& start,
                                                                 const Solver& solver,
                                                                 ScalarisedTally* tally) const {
  const auto weighted = [&] {
    std::vector<CriterionTarget> goal = targets();
    if (s.weights.size() != goal.size()) {
      throw std::invalid_argument("a weighted scalarisation needs one weight per objective");
    }
    for (std::size_t c = 0; c < goal.size(); ++c) goal[c].weight = s.weights[c];
    return goal;
  };
  switch (s.kind) {
    case Scalarisation::Kind::kOwnWeights:
      return SolveTowards(start, targets(), solver, tally);
    case Scalarisation::Kind::kWeighted:
      return SolveTowards(start, weighted(), solver, tally);
    case Scalarisation::Kind::kSingle:
      return SolveTowards(start, {targets().at(static_cast<std::size_t>(s.objective))}, solver,
                          tally);
    case Scalarisation::Kind::kEpsilonConstraint:
      return EpsilonConstraint(s, start, solver, tally);
  }
  return std::nullopt;
}

std::optional<Eigen::VectorXd> DesignObjectives::SolveTowards(const Eigen::VectorXd& x0,
                                                              std::vector<CriterionTarget> goal,
                                                              const Solver& solver,
                                                              ScalarisedTally* tally) const {
  WholeMechanismSpec at = spec();
  at.targets = std::move(goal);
  at.start = Joints(x0.data());
  const WholeMechanismSolve solve = SolveWholeMechanism(mechanism(), at, solver);
  for (const SolverSummary& stage : solve.stages) {
    ++tally->solves;
    tally->calls += stage.evaluations.problem_calls();
  }
  if (solve.joints.empty()) return std::nullopt;
  return Parameters(solve.joints);
}

// The targets other than s.objective, weighed by s.weights, with s.objective's RMS deviation held
// within s.slack of its value at the start.
std::optional<Eigen::VectorXd> DesignObjectives::EpsilonConstraint(const Scalarisation& s,
                                                                   const Eigen::VectorXd& start,
                                                                   const Solver& solver,
                                                                   ScalarisedTally* tally) const {
  const std::size_t c = static_cast<std::size_t>(s.objective);
  WholeMechanismSpec others = spec();
  others.start = Joints(start.data());
  others.targets = targets();
  if (s.weights.size() != others.targets.size() || c >= others.targets.size()) {
    throw std::invalid_argument("an ε-constraint scalarisation needs one weight per objective");
  }
  for (std::size_t k = 0; k < others.targets.size(); ++k) others.targets[k].weight = s.weights[k];
  others.targets.erase(others.targets.begin() + static_cast<std::ptrdiff_t>(c));
  WholeMechanismSpec own = others;
  own.targets = {targets()[c]};
  const WholeMechanismProblem objective(mechanism(), others);
  const WholeMechanismProblem bounded(mechanism(), own);
  const Eigen::VectorXd at_start = objective.start();
  double mean_square = 0.0;
  if (!RmsBoundedProblem(objective, bounded, 0.0)
           .Constraints(at_start.data(), &mean_square, nullptr)) {
    return std::nullopt;
  }
  const RmsBoundedProblem problem(objective, bounded, std::sqrt(mean_square) + s.slack);
  const SolverSummary summary = solver.Solve(problem);
  ++tally->solves;
  tally->calls += summary.evaluations.problem_calls();
  if (summary.parameters.size() != at_start.size() || !summary.parameters.allFinite()) {
    return std::nullopt;
  }
  return Parameters(objective.Joints(summary.parameters.data()));
}

bool DesignObjectives::Objectives(const double* x, double* objectives) const {
  const int m = objective_count();
  Eigen::VectorXd residuals(problem_.residual_count());
  if (!problem_.Residuals(x, residuals.data(), nullptr) || !residuals.allFinite()) {
    std::fill(objectives, objectives + m, kUnassembledObjective);
    return false;
  }
  const Eigen::Index n = static_cast<Eigen::Index>(problem_.positions());
  for (int c = 0; c < m; ++c) {
    // With weight 1 a residual is (achieved − target)/tolerance.
    const auto r = residuals.segment(c * n, n);
    const double value =
        measure_ == DeviationMeasure::kRms
            ? std::sqrt(r.squaredNorm() / static_cast<double>(n))
            : r.cwiseAbs().maxCoeff() * targets()[static_cast<std::size_t>(c)].criterion.tolerance;
    objectives[c] = std::min(value, 0.5 * kUnassembledObjective);
  }
  return true;
}

}  // namespace suspopt
