#include "apps/analyze_command.h"

#include <algorithm>
#include <iostream>
#include <memory>
#include <string>

#include "apps/analyze_axle.h"
#include "apps/curve_plot.h"
#include "apps/exit_codes.h"
#include "apps/option_checks.h"
#include "apps/plot_files.h"
#include "apps/travel_option.h"
#include "core/common/error.h"
#include "core/io/curves_output.h"
#include "core/io/mechanism_file.h"
#include "core/kinematics/newton_sweep.h"
#include "usecases/analyze.h"

namespace suspopt::cli {
namespace {

// `analyze --rack`: the rack swept at design travel, or with --travel a grid.
int RunRackAnalysis(const AnalyzeOptions& options, const Mechanism& mechanism,
                    const NewtonOptions& newton) {
  if (!mechanism.steering()) {
    throw InputError(options.mechanism + ": --rack needs a steering block in the mechanism file");
  }
  const SteeringAnalysis analysis = AnalyzeSteering(
      mechanism,
      {.newton = newton,
       .rack = options.rack.empty() ? std::nullopt : std::optional(ParseTravelOption(options.rack)),
       .travel_grid = options.travel_given});
  if (analysis.design_solved) {
    if (!options.out.empty()) WriteCurvesFile(options.out, mechanism, nullptr, analysis.rows);
    if (!options.quiet) WriteSteeringTable(mechanism, analysis.rows, options.every_mm, std::cout);
  }
  if (!analysis.complete) {
    std::cerr << "suspopt analyze: " << options.mechanism << ": " << analysis.failure << "\n";
    return kIncompleteSweep;
  }
  return kSuccess;
}

int RunAnalyze(const AnalyzeOptions& options) {
  const NewtonOptions newton{.tolerance_mm = options.tolerance_mm,
                             .predictor = *ParsePredictor(options.predictor)};
  if (!options.sweep.empty() || !options.roll.empty()) return RunAxleAnalysis(options, newton);
  CheckOutputPaths({options.mechanism}, OutputsOf(options));
  if (options.rack_given && !options.plot.empty()) {
    throw UsageError("--plot draws the travel sweep; it does not combine with --rack");
  }
  const Mechanism mechanism = [&] {
    if (!options.travel_given) return LoadMechanism(options.mechanism);
    MechanismDescription description = LoadMechanism(options.mechanism).description();
    description.travel = ParseTravelOption(options.travel);
    return Mechanism(std::move(description));
  }();
  if (options.rack_given) return RunRackAnalysis(options, mechanism, newton);
  const TravelAnalysis analysis =
      AnalyzeTravel(mechanism, {.newton = newton, .with_channels = !options.out.empty()});
  if (analysis.design_solved()) {
    if (analysis.channels)
      WriteCurvesFile(options.out, mechanism, &analysis.sweep, *analysis.channels);
    if (!options.plot.empty()) PlotPaperCriteria(mechanism, analysis.sweep, PlotStem(options.plot));
    if (!options.quiet) WriteCurvesTable(mechanism, analysis.curves, options.every_mm, std::cout);
  }
  if (!analysis.complete()) {
    std::cerr << "suspopt analyze: " << options.mechanism << ": " << analysis.failure() << "\n";
    return kIncompleteSweep;
  }
  return kSuccess;
}

}  // namespace

void AddAnalyzeCommand(CLI::App& app, std::function<int()>* run) {
  auto options = std::make_shared<AnalyzeOptions>();
  CLI::App* cmd = app.add_subcommand(
      "analyze",
      "Kinematic analysis: sweep the wheel travel with the paper's Newton method and report toe, "
      "camber, track and wheelbase variations (signs: docs/conventions.md) and, with --out, "
      "every channel");
  cmd->add_option("mechanism", options->mechanism, "Mechanism file (YAML)")->required();
  CLI::Option* travel =
      cmd->add_option("--travel", options->travel,
                      "Override the travel as FROM:TO:STEP in mm, e.g. --travel -80:80:1")
          ->check(TravelValue());
  CLI::Option* rack =
      cmd->add_option("--rack", options->rack,
                      "Sweep the steering rack as FROM:TO:STEP in mm (empty: the file's "
                      "steering.travel) at design travel; with --travel, a grid travel × rack")
          ->expected(0, 1);
  cmd->add_option("--sweep", options->sweep,
                  "An axle's sweep (a file with an axle block, docs/axles.md): bump (both "
                  "wheels over --travel or the file's travel), roll (the left wheel up, the "
                  "right down), steer (the rack over --rack or steering.travel), or FILE.csv "
                  "(columns travel_mm_left, travel_mm_right, rack_mm); --every counts rows");
  cmd->add_option("--roll", options->roll,
                  "With --sweep roll: the body's roll angles as FROM:TO:STEP in degrees (+ = the "
                  "left side rises) at the design heave, instead of opposite travels")
      ->check(TravelValue());
  cmd->add_option("--out", options->out,
                  "Write the curves to FILE.csv, or FILE.json (by extension)");
  cmd->add_option("--plot", options->plot,
                  "Draw the track, wheelbase, toe and camber variations over the travel to "
                  "FILE.svg and FILE.png (gnuplot)");
  cmd->add_option("--every", options->every_mm, "Table row spacing on stdout, mm")
      ->check(FiniteNumber(0.0, 1e4))
      ->capture_default_str();
  cmd->add_option("--predictor", options->predictor,
                  "First guess at each position: previous (the paper), or extrapolated from "
                  "the previous positions: secant, quadratic, cubic")
      ->check(CLI::IsMember(PredictorNames()))
      ->capture_default_str();
  cmd->add_option("--tolerance", options->tolerance_mm,
                  "Newton tolerance on update and residual, mm")
      ->check(FiniteNumber(0.0, 1.0))
      ->capture_default_str();
  cmd->add_flag("--quiet", options->quiet, "Do not print the table");
  cmd->callback([options, run, travel, rack] {
    options->travel_given = travel->count() > 0;
    options->rack_given = rack->count() > 0;
    *run = [options] { return RunAnalyze(*options); };
  });
}

}  // namespace suspopt::cli
