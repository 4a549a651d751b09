// The target options shared by `optimize` and `pareto`: curves from a file, the synthesis block's
// scaled curves, and gradients, turned into the whole-mechanism problem's targets.
#pragma once

#include <CLI/CLI.hpp>
#include <functional>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "core/kinematics/criterion.h"
#include "core/kinematics/mechanism.h"
#include "problems/design_targets.h"
#include "problems/whole_mechanism_problem.h"

namespace suspopt::cli {

// The target options as typed.
struct TargetOptions {
  std::string curves_csv;              // --targets
  std::vector<std::string> gradients;  // --gradient CRITERION=RATE items
  std::vector<std::string> free;       // --free CRITERION names
};

// Adds --targets, --gradient and --free to `cmd`, into *options.
void AddTargetOptions(CLI::App* cmd, TargetOptions* options);

// "CRITERION=NUMBER" with a known criterion and a finite decimal number; nothing otherwise.
std::optional<std::pair<Criterion, double>> ParseCriterionValue(const std::string& item);

// CRITERION=NUMBER items of `option`, each criterion at most once and each number `plausible`.
// Throws UsageError naming `option`, what is `expected` and the first bad item.
std::vector<std::pair<Criterion, double>> ParseCriterionValues(
    const std::string& option, const std::vector<std::string>& items, const std::string& expected,
    const std::function<bool(double)>& plausible);

// --gradient items (CRITERION=RATE, |RATE| ≤ 1000 per mm of travel).
std::vector<std::pair<Criterion, double>> ParseGradients(const std::vector<std::string>& items);

// The request of `options` (the gradients parsed: ParseGradients).
TargetRequest ParseTargetOptions(const TargetOptions& options);

}  // namespace suspopt::cli
