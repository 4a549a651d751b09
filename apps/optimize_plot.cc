#include "apps/optimize_plot.h"

#include <optional>
#include <vector>

#include "apps/curve_plot.h"

namespace suspopt::cli {

void PlotOptimization(const OptimizeResult& result, const std::string& path_stem, bool measured) {
  const Mechanism& mechanism = result.initial.mechanism;
  const std::vector<CriterionTarget>& targets = result.targets.targets;
  const std::vector<std::vector<double>> initial = CriterionCurves(mechanism, targets);
  const std::vector<std::vector<double>> optimized = CriterionCurves(*result.result, targets);
  std::optional<std::vector<std::vector<double>>> per_joint;
  if (result.per_joint_deviation) per_joint = CriterionCurves(*result.per_joint, targets);
  std::vector<CurvePanel> panels;
  for (std::size_t c = 0; c < targets.size(); ++c) {
    const Criterion& criterion = targets[c].criterion;
    CurvePanel panel{
        .title = std::string(criterion.name) + " variation (" + std::string(criterion.sign) + ")",
        .unit = std::string(criterion.unit),
        .series = {{"initial", initial[c], "lw 2 lc rgb 'black'"},
                   measured ? CurveSeries{.label = "measured",
                                          .values = targets[c].target,
                                          .style = "pt 7 ps 0.5 lc rgb '#777777'",
                                          .points = true}
                            : CurveSeries{.label = "target",
                                          .values = targets[c].target,
                                          .style = "lw 2 dt 2 lc rgb '#777777'"}}};
    if (per_joint) {
      panel.series.push_back({"per-joint synthesis", (*per_joint)[c], "lw 1.5 lc rgb '#1f77b4'"});
    }
    panel.series.push_back({"result", optimized[c], "lw 2 lc rgb '#d62728'"});
    panels.push_back(std::move(panel));
  }
  PlotCurvePanels(mechanism.name() +
                      (measured ? ": identification (" : ": whole-mechanism optimisation (") +
                      result.best_run().solver + ")",
                  TravelGrid::FromRange(mechanism.description().travel).travel, panels, path_stem);
}

}  // namespace suspopt::cli
