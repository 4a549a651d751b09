// `suspopt import suspension-explorer GEOMETRY.yaml [--sweep SWEEP.yaml] --out MECH.yaml`: another
// tool's files as suspopt's mechanism file (docs/import.md).
#pragma once

#include <CLI/CLI.hpp>
#include <functional>

namespace suspopt::cli {

// Adds the subcommand to `app`; `*run` is set to the action to call after parsing, which returns
// the process exit status.
void AddImportCommand(CLI::App& app, std::function<int()>* run);

}  // namespace suspopt::cli
