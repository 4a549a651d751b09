#include "apps/import_command.h"

#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "apps/exit_codes.h"
#include "apps/option_checks.h"
#include "core/common/names.h"
#include "usecases/import_mechanism.h"

namespace suspopt::cli {
namespace {

struct ImportOptions {
  ImportRequest request;
  std::string sweep;
  double brake_front = 0.0;  // request.options' when given
  double drive_front = 0.0;
  bool quiet = false;
};

int RunImport(ImportOptions& options) {
  ImportRequest& request = options.request;
  std::vector<std::string> inputs = {request.geometry};
  if (!options.sweep.empty()) {
    request.sweep = options.sweep;
    inputs.push_back(options.sweep);
  }
  CheckOutputPaths(inputs, {request.out});  // before the peer's files are read
  const ImportOutcome outcome = ConvertSuspensionExplorer(request);
  CheckOutputPaths(inputs, outcome.paths());
  WriteImport(outcome);
  for (const std::string& note : outcome.notes) {
    std::cerr << "suspopt import: note: " << Printable(note, 400) << "\n";
  }
  if (options.quiet) return kSuccess;
  std::cout << "wrote " << outcome.mechanism << (outcome.axle ? " (an axle)" : " (a corner)")
            << "\n";
  if (outcome.right_file) std::cout << "wrote " << *outcome.right_file << " (its right corner)\n";
  if (outcome.sweep_table) {
    std::cout << "wrote " << *outcome.sweep_table << " (the sweep: " << outcome.sweep_positions
              << " positions; suspopt analyze " << outcome.mechanism << " --sweep "
              << *outcome.sweep_table << ")\n";
  }
  return kSuccess;
}

}  // namespace

void AddImportCommand(CLI::App& app, std::function<int()>* run) {
  auto options = std::make_shared<ImportOptions>();
  CLI::App* cmd = app.add_subcommand(
      "import", "Another tool's suspension files as a suspopt mechanism file (docs/import.md)");
  cmd->require_subcommand(1);
  CLI::App* peer = cmd->add_subcommand(
      "suspension-explorer",
      "suspension-explorer's geometry YAML (double wishbone or MacPherson, corner or axle; its "
      "actuation, spring, damper, anti-roll and heave-link types, ISO 8855 frame and tyre size) "
      "and, optionally, its sweep YAML");
  peer->add_option("geometry", options->request.geometry, "Its geometry file (YAML)")->required();
  peer->add_option("--sweep", options->sweep,
                   "Its sweep file (YAML): a corner's becomes the travel or rack range, an "
                   "axle's a sweep table beside OUT (OUT.sweep.csv)");
  peer->add_option("--out", options->request.out, "The mechanism file to write (YAML)")->required();
  CLI::Option* brake =
      peer->add_option("--brake-front", options->brake_front,
                       "The front axle's share of braking, when the file has no front_brake_bias")
          ->check(FiniteNumber(0.0, 1.0, true));
  CLI::Option* drive =
      peer->add_option("--drive-front", options->drive_front,
                       "The front axle's share of drive, when the file has no driven_axle")
          ->check(FiniteNumber(0.0, 1.0, true));
  peer->add_flag("--quiet", options->quiet, "Print nothing but errors and notes");
  peer->callback([options, run, brake, drive] {
    SuspensionExplorerOptions& split = options->request.options;
    if (brake->count() > 0) split.brake_front_fraction = options->brake_front;
    if (drive->count() > 0) split.drive_front_fraction = options->drive_front;
    *run = [options] { return RunImport(*options); };
  });
}

}  // namespace suspopt::cli
