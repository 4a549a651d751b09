// `suspopt pareto`: the Pareto front of the whole mechanism's criteria inside the envelopes.
#pragma once

#include <CLI/CLI.hpp>
#include <functional>

namespace suspopt::cli {

// Adds the subcommand to `app`; `*run` is set to the action to call after parsing, which returns
// the process exit status.
void AddParetoCommand(CLI::App& app, std::function<int()>* run);

}  // namespace suspopt::cli
