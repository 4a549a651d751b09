#include "problems/design_objectives.h"

#include <algorithm>
#include <cmath>

#include "core/common/error.h"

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
    : mechanism_(mechanism),
      spec_(Unconstrained(std::move(spec))),
      problem_(mechanism, spec_),
      measure_(measure) {
  lower_ = problem_.lower_bounds();
  upper_ = problem_.upper_bounds();
  WholeMechanismSpec at_design = spec_;
  at_design.start.clear();
  const Eigen::VectorXd design = WholeMechanismProblem(mechanism_, at_design).start();
  constexpr double kUnboundedHalfWidthMm = 50.0;
  for (Eigen::Index k = 0; k < lower_.size(); ++k) {
    if (!std::isfinite(lower_(k))) lower_(k) = design(k) - kUnboundedHalfWidthMm;
    if (!std::isfinite(upper_(k))) upper_(k) = design(k) + kUnboundedHalfWidthMm;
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
  WholeMechanismSpec at = spec_;
  at.start = joints;
  at.bounded = false;  // joints outside the envelopes still have parameters
  return WholeMechanismProblem(mechanism_, at).start();
}

bool DesignObjectives::Evaluate(const double* x, double* objectives) const {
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
