#include "apps/analyze_command.h"

#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "apps/exit_codes.h"
#include "apps/option_checks.h"
#include "apps/travel_option.h"
#include "core/curves_output.h"
#include "core/error.h"
#include "core/mechanism_file.h"
#include "core/newton_sweep.h"
#include "core/output_file.h"

namespace suspopt::cli {
namespace {

struct AnalyzeOptions {
  std::string mechanism;
  std::string travel;
  bool travel_given = false;
  std::string out;
  double every_mm = 10.0;
  std::string predictor = "cubic";
  double tolerance_mm = 1e-10;
  bool quiet = false;
};

bool EndsWith(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() &&
         s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

int RunAnalyze(const AnalyzeOptions& options) {
  if (!options.out.empty()) CheckOutputPaths({options.mechanism}, {options.out});
  const Mechanism mechanism = [&] {
    if (!options.travel_given) return LoadMechanism(options.mechanism);
    MechanismDescription description = LoadMechanism(options.mechanism).description();
    description.travel = ParseTravelOption(options.travel);
    return Mechanism(std::move(description));
  }();
  NewtonOptions newton;
  newton.tolerance_mm = options.tolerance_mm;
  newton.predictor = options.predictor == "previous"    ? Predictor::kPrevious
                     : options.predictor == "secant"    ? Predictor::kSecant
                     : options.predictor == "quadratic" ? Predictor::kQuadratic
                                                        : Predictor::kCubic;
  SweepData sweep(TravelGrid::FromRange(mechanism.description().travel),
                  /*with_velocities=*/!options.out.empty());
  RunSweep(mechanism, newton, sweep);
  if (!sweep.design_solved) {
    std::cerr << "suspopt analyze: " << options.mechanism
              << ": the design position does not solve: " << ToString(sweep.bump.failure.status)
              << "\n";
    return kIncompleteSweep;
  }
  const KinematicCurves curves = ComputeKinematicCurves(mechanism, sweep);
  if (!options.out.empty()) {
    std::ostringstream out;
    const ChannelTable table = ComputeChannelTable(mechanism, sweep, ApplicableChannels(mechanism));
    if (EndsWith(options.out, ".json")) {
      out << CurvesToJson(mechanism, sweep, table).dump(1) << "\n";
    } else {
      WriteCurvesCsv(table, sweep, out);
    }
    WriteOutputFile(options.out, out.str());
  }
  if (!options.quiet) WriteCurvesTable(mechanism, curves, options.every_mm, std::cout);
  if (!sweep.complete()) {
    std::cerr << "suspopt analyze: " << options.mechanism << ": " << sweep.Describe() << "\n";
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
      "camber, track (dE) and wheelbase (dL) variations");
  cmd->add_option("mechanism", options->mechanism, "Mechanism file (YAML)")->required();
  CLI::Option* travel =
      cmd->add_option("--travel", options->travel,
                      "Override the travel as FROM:TO:STEP in mm (write --travel=-80:80:1)")
          ->check(TravelValue());
  cmd->add_option("--out", options->out,
                  "Write the curves to FILE.csv, or FILE.json (by extension)");
  cmd->add_option("--every", options->every_mm, "Table row spacing on stdout, mm")
      ->check(FiniteNumber(0.0, 1e4))
      ->capture_default_str();
  cmd->add_option("--predictor", options->predictor,
                  "First guess at each position: previous (the paper), or extrapolated from "
                  "the previous positions: secant, quadratic, cubic")
      ->check(CLI::IsMember({"previous", "secant", "quadratic", "cubic"}))
      ->capture_default_str();
  cmd->add_option("--tolerance", options->tolerance_mm,
                  "Newton tolerance on update and residual, mm")
      ->check(FiniteNumber(0.0, 1.0))
      ->capture_default_str();
  cmd->add_flag("--quiet", options->quiet, "Do not print the table");
  cmd->callback([options, run, travel] {
    options->travel_given = travel->count() > 0;
    *run = [options] { return RunAnalyze(*options); };
  });
}

}  // namespace suspopt::cli
