#include "apps/analyze_command.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <limits>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "apps/curve_plot.h"
#include "apps/exit_codes.h"
#include "apps/option_checks.h"
#include "apps/plot_files.h"
#include "apps/travel_option.h"
#include "core/common/error.h"
#include "core/io/curves_output.h"
#include "core/io/mechanism_file.h"
#include "core/io/output_file.h"
#include "core/kinematics/ackermann.h"
#include "core/kinematics/criterion.h"
#include "core/kinematics/newton_sweep.h"

namespace suspopt::cli {
namespace {

struct AnalyzeOptions {
  std::string mechanism;
  std::string travel;
  bool travel_given = false;
  std::string rack;
  bool rack_given = false;
  std::string out;
  std::string plot;
  double every_mm = 10.0;
  std::string predictor = "cubic";
  double tolerance_mm = 1e-10;
  bool quiet = false;
};

bool EndsWith(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() &&
         s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

// The rows of `table` whose rack lies in [from, to].
ChannelTable RowsInRackRange(const ChannelTable& table, const TravelRange& range) {
  ChannelTable rows = table;
  rows.travel.clear();
  rows.rack.clear();
  rows.max_residual_mm.clear();
  rows.iterations.clear();
  for (auto& column : rows.columns) column.clear();
  for (std::size_t i = 0; i < table.size(); ++i) {
    if (table.rack[i] < range.from - 1e-9 || table.rack[i] > range.to + 1e-9) continue;
    rows.travel.push_back(table.travel[i]);
    rows.rack.push_back(table.rack[i]);
    rows.max_residual_mm.push_back(table.max_residual_mm[i]);
    rows.iterations.push_back(table.iterations[i]);
    for (std::size_t c = 0; c < table.columns.size(); ++c) {
      rows.columns[c].push_back(table.columns[c][i]);
    }
  }
  return rows;
}

void WriteRackTable(const Mechanism& mechanism, const ChannelTable& table, double every_mm,
                    std::ostream& out) {
  char line[256];
  out << mechanism.name() << ": steering over the rack travel\n";
  std::snprintf(line, sizeof line, "%9s %9s %10s %10s %10s %10s\n", "travel", "rack", "steer",
                "toe", "camber", "ackermann");
  out << line;
  std::snprintf(line, sizeof line, "%9s %9s %10s %10s %10s %10s\n", "mm", "mm", "deg", "deg", "deg",
                "%");
  out << line;
  const bool ackermann = !table.channels.empty() && table.channels.back().name == "ackermann_pct";
  for (std::size_t i = 0; i < table.size(); ++i) {
    const double phase = std::remainder(table.rack[i], every_mm);
    const bool end = i == 0 || i + 1 == table.size() || table.travel[i] != table.travel[i - 1] ||
                     table.travel[i] != table.travel[i + 1];
    if (!end && std::abs(phase) > 1e-9) continue;
    std::snprintf(line, sizeof line, "%9.2f %9.2f %10.4f %10.4f %10.4f %10.2f\n", table.travel[i],
                  table.rack[i], table.column("steer_deg")[i], table.column("toe_deg")[i],
                  table.column("camber_deg")[i],
                  ackermann ? table.columns.back()[i] : std::numeric_limits<double>::quiet_NaN());
    out << line;
  }
}

void WriteTable(const std::string& path, const Mechanism& mechanism, const SweepData* sweep,
                const ChannelTable& table) {
  std::ostringstream out;
  if (EndsWith(path, ".json")) {
    nlohmann::json json =
        sweep != nullptr ? CurvesToJson(mechanism, *sweep, table) : CurvesToJson(mechanism, table);
    out << json.dump(1) << "\n";
  } else {
    WriteCurvesCsv(table, out);
  }
  WriteOutputFile(path, out.str());
}

// `analyze --rack`: the rack swept at design travel, or with --travel a grid (one travel sweep
// per rack position, each started from the rack sweep's pose). The rack is swept over the range
// mirrored about 0 as well, for the other wheel's angle (Ackermann).
int RunRackAnalysis(const AnalyzeOptions& options, const Mechanism& mechanism,
                    const NewtonOptions& newton) {
  if (!mechanism.steering()) {
    throw InputError(options.mechanism + ": --rack needs a steering block in the mechanism file");
  }
  const TravelRange requested = options.rack.empty() ? mechanism.description().steering->travel
                                                     : ParseTravelOption(options.rack);
  const double reach = std::max(-requested.from, requested.to);
  SweepData rack(TravelGrid::FromRange({-reach, reach, requested.step}), /*with_velocities=*/true);
  rack.input = SweepInput::kRack;
  RunSweep(mechanism, newton, rack);
  if (!rack.design_solved) {
    std::cerr << "suspopt analyze: " << options.mechanism
              << ": the design position does not solve: " << ToString(rack.bump.failure.status)
              << "\n";
    return kIncompleteSweep;
  }
  const std::vector<Channel> channels = ApplicableChannels(mechanism);
  ChannelTable all = ComputeChannelTable(mechanism, rack, channels);
  bool complete = true;
  std::string incomplete;
  const double reached_from = rack.grid.travel[rack.first_solved];
  const double reached_to = rack.grid.travel[rack.last_solved];
  if (reached_from > requested.from + 1e-9 || reached_to < requested.to - 1e-9) {
    complete = false;
    incomplete = rack.Describe();
  }
  if (options.travel_given) {
    // One travel sweep per rack position; the design row of each is its rack sweep position.
    ChannelTable grid;
    bool first = true;
    for (std::size_t k = rack.first_solved; k <= rack.last_solved; ++k) {
      SweepData sweep(TravelGrid::FromRange(mechanism.description().travel), true);
      sweep.rack_mm = rack.grid.travel[k];
      sweep.start = rack.poses[k];
      RunSweep(mechanism, newton, sweep);
      if (!sweep.complete() && complete) {
        complete = false;
        incomplete = "at rack " + std::to_string(rack.grid.travel[k]) + " mm: " + sweep.Describe();
      }
      if (!sweep.design_solved) continue;
      const ChannelTable table = ComputeChannelTable(mechanism, sweep, channels);
      if (first) {
        grid = table;
        first = false;
      } else {
        grid.Append(table);
      }
    }
    all = grid;
  }
  ChannelTable rows = RowsInRackRange(all, requested);
  if (mechanism.vehicle() && mechanism.vehicle()->track) AddAckermannColumn(mechanism, all, rows);
  if (!options.out.empty()) WriteTable(options.out, mechanism, nullptr, rows);
  if (!options.quiet) WriteRackTable(mechanism, rows, options.every_mm, std::cout);
  if (!complete) {
    std::cerr << "suspopt analyze: " << options.mechanism << ": " << incomplete << "\n";
    return kIncompleteSweep;
  }
  return kSuccess;
}

// The paper's four criteria over the travel, conventional signs (docs/conventions.md).
void PlotAnalysis(const Mechanism& mechanism, const SweepData& sweep, const std::string& stem) {
  std::vector<Channel> channels;
  for (const Criterion& criterion : PaperCriteria()) {
    channels.push_back(*FindChannel(criterion.channel));
  }
  const ChannelTable table = ComputeChannelTable(mechanism, sweep, channels);
  std::vector<CurvePanel> panels;
  for (const Criterion& criterion : PaperCriteria()) {
    panels.push_back(
        {.title = std::string(criterion.name) + " variation (" + std::string(criterion.sign) + ")",
         .unit = std::string(criterion.unit),
         .series = {{.label = std::string(criterion.channel),
                     .values = table.column(criterion.channel),
                     .style = "lw 2 lc rgb 'black'"}}});
  }
  PlotCurvePanels(mechanism.name() + ": kinematic functions over the wheel travel", table.travel,
                  panels, stem);
}

int RunAnalyze(const AnalyzeOptions& options) {
  {
    std::vector<std::string> outputs;
    if (!options.out.empty()) outputs.push_back(options.out);
    if (!options.plot.empty()) {
      for (const std::string& path : PlotPaths(PlotStem(options.plot))) outputs.push_back(path);
    }
    CheckOutputPaths({options.mechanism}, outputs);
  }
  if (options.rack_given && !options.plot.empty()) {
    throw UsageError("--plot draws the travel sweep; it does not combine with --rack");
  }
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
  if (options.rack_given) return RunRackAnalysis(options, mechanism, newton);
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
    const ChannelTable table = ComputeChannelTable(mechanism, sweep, ApplicableChannels(mechanism));
    WriteTable(options.out, mechanism, &sweep, table);
  }
  if (!options.plot.empty()) PlotAnalysis(mechanism, sweep, PlotStem(options.plot));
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
      ->check(CLI::IsMember({"previous", "secant", "quadratic", "cubic"}))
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
