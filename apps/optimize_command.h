// `suspopt optimize`: the whole mechanism at once, inside its chassis envelopes.
#pragma once

#include <CLI/CLI.hpp>
#include <functional>

namespace suspopt::cli {

// Adds the subcommand to `app`; `*run` is set to the action to call after parsing, which returns
// the process exit status.
void AddOptimizeCommand(CLI::App& app, std::function<int()>* run);

}  // namespace suspopt::cli
