// `suspopt identify`: a mechanism's chassis joints fitted to measured curves, with the standard
// error of every coordinate.
#pragma once

#include <CLI/CLI.hpp>
#include <functional>

namespace suspopt::cli {

// Adds the subcommand to `app`; `*run` is set to the action to call after parsing, which returns
// the process exit status.
void AddIdentifyCommand(CLI::App& app, std::function<int()>* run);

}  // namespace suspopt::cli
