// `suspopt report RESULT.json --html OUT.html`: a command's result record as one self-contained
// page with its tables, curves and a 3D view of the mechanism (docs/report.md).
#pragma once

#include <CLI/CLI.hpp>
#include <functional>

namespace suspopt::cli {

// Adds the subcommand to `app`; `*run` is set to the action to call after parsing, which returns
// the process exit status.
void AddReportCommand(CLI::App& app, std::function<int()>* run);

}  // namespace suspopt::cli
