// `suspopt bench`: solver comparison studies on the reference suites.
#pragma once

#include <CLI/CLI.hpp>
#include <functional>

namespace suspopt::cli {

// Adds the subcommand to `app`; `*run` is set to the action to call after parsing.
void AddBenchCommand(CLI::App& app, std::function<int()>* run);

}  // namespace suspopt::cli
