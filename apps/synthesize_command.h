// `suspopt synthesize`: the paper's multi-criteria synthesis of the chassis joints.
#pragma once

#include <CLI/CLI.hpp>
#include <functional>

namespace suspopt::cli {

// Adds the subcommand to `app`; `*run` is set to the action to call after parsing.
void AddSynthesizeCommand(CLI::App& app, std::function<int()>* run);

}  // namespace suspopt::cli
