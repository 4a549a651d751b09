#include "problems/criterion_target.h"

#include <algorithm>
#include <cmath>

#include "core/common/error.h"
#include "core/kinematics/channel.h"

namespace suspopt {

std::vector<std::vector<double>> CriterionCurvesOf(const Mechanism& mechanism,
                                                   const SweepData& sweep,
                                                   const std::vector<CriterionTarget>& targets) {
  std::vector<Channel> channels;
  for (const CriterionTarget& t : targets) channels.push_back(*FindChannel(t.criterion.channel));
  const ChannelTable table = ComputeChannelTable(mechanism, sweep, channels);
  std::vector<std::vector<double>> curves;
  for (const CriterionTarget& t : targets) {
    Criterion criterion = t.criterion;
    if (t.absolute) criterion.from_design = false;
    curves.push_back(
        CriterionCurve(criterion, table, sweep.grid.design_index - sweep.first_solved));
  }
  return curves;
}

std::vector<std::vector<double>> CriterionCurves(const Mechanism& mechanism,
                                                 const std::vector<CriterionTarget>& targets,
                                                 const NewtonOptions& newton) {
  SweepData sweep(TravelGrid::FromRange(mechanism.description().travel));
  RunSweep(mechanism, newton, sweep);
  if (!sweep.complete()) {
    throw InputError(mechanism.name() + ": cannot assemble over the travel: " + sweep.Describe());
  }
  return CriterionCurvesOf(mechanism, sweep, targets);
}

WeightedDeviation WeightedRmsDeviation(const Mechanism& mechanism,
                                       const std::vector<CriterionTarget>& targets,
                                       const NewtonOptions& newton) {
  const std::vector<std::vector<double>> curves = CriterionCurves(mechanism, targets, newton);
  WeightedDeviation result;
  double total = 0.0;
  std::size_t count = 0;
  for (std::size_t c = 0; c < targets.size(); ++c) {
    double sum = 0.0, max_abs = 0.0;
    for (std::size_t i = 0; i < curves[c].size(); ++i) {
      const double e = curves[c][i] - targets[c].target.at(i);
      const double d = e / targets[c].criterion.tolerance;
      sum += d * d;
      max_abs = std::max(max_abs, std::abs(e));
    }
    result.per_criterion.push_back(std::sqrt(sum / static_cast<double>(curves[c].size())));
    result.max_abs.push_back(max_abs);
    total += sum;
    count += curves[c].size();
  }
  result.total = std::sqrt(total / static_cast<double>(count));
  return result;
}

}  // namespace suspopt
