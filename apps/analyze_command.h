// `suspopt analyze`: kinematic analysis of a mechanism over its travel.
#pragma once

#include <CLI/CLI.hpp>
#include <functional>

namespace suspopt::cli {

// Adds the subcommand to `app`; `*run` is set to the action to call after parsing, which returns
// the process exit status.
void AddAnalyzeCommand(CLI::App& app, std::function<int()>* run);

}  // namespace suspopt::cli
