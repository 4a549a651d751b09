#include "apps/analyze_axle.h"

#include <algorithm>
#include <iostream>

#include "apps/axle_plot.h"
#include "apps/exit_codes.h"
#include "apps/option_checks.h"
#include "apps/plot_files.h"
#include "apps/travel_option.h"
#include "core/common/error.h"
#include "core/io/axle_output.h"
#include "core/io/mechanism_file.h"
#include "usecases/analyze.h"

namespace suspopt::cli {

std::vector<std::string> OutputsOf(const AnalyzeOptions& options) {
  std::vector<std::string> outputs;
  if (!options.out.empty()) outputs.push_back(options.out);
  if (!options.plot.empty()) {
    for (const std::string& path : PlotPaths(PlotStem(options.plot))) outputs.push_back(path);
  }
  return outputs;
}

int RunAxleAnalysis(const AnalyzeOptions& options, const NewtonOptions& newton) {
  if (!options.roll.empty() && options.sweep != "roll") {
    throw UsageError("--roll gives the angles of --sweep roll");
  }
  const AxleDesign design = LoadAxleDesign(options.mechanism);
  std::vector<std::string> inputs = AxleFiles(options.mechanism, design);
  if (!IsAxleSweepKind(options.sweep)) inputs.push_back(options.sweep);
  CheckOutputPaths(inputs, OutputsOf(options));
  const AxleMechanism axle = design.Build();
  const AxleSweepSpec spec{
      .sweep = options.sweep,
      .travel =
          options.travel_given ? std::optional(ParseTravelOption(options.travel)) : std::nullopt,
      .rack = options.rack.empty() ? std::nullopt : std::optional(ParseTravelOption(options.rack)),
      .roll_deg =
          options.roll.empty() ? std::nullopt : std::optional(ParseTravelOption(options.roll)),
      .newton = newton};
  const AxleAnalysis analysis =
      AnalyzeAxle(axle, AxlePathOf(axle, spec, options.mechanism), newton);
  if (analysis.table) {
    if (!options.out.empty()) WriteAxleFile(options.out, axle, analysis.sweep, *analysis.table);
    if (!options.plot.empty()) {
      PlotAxleSweep(axle.name(), analysis.sweep.path, *analysis.table, PlotStem(options.plot));
    }
    if (!options.quiet) {
      const auto every = static_cast<std::size_t>(std::max(1.0, options.every_mm));
      WriteAxleSummary(*analysis.table, every, std::cout);
    }
  }
  if (!analysis.complete()) {
    std::cerr << "suspopt analyze: " << options.mechanism << ": " << analysis.failure() << "\n";
    return kIncompleteSweep;
  }
  return kSuccess;
}

}  // namespace suspopt::cli
