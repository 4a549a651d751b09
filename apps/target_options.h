// The target options shared by `optimize` and `pareto`: curves from a file, the synthesis block's
// scaled curves, and gradients, turned into the whole-mechanism problem's targets.
#pragma once

#include <CLI/CLI.hpp>
#include <functional>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "core/criterion.h"
#include "core/mechanism.h"
#include "problems/whole_mechanism_problem.h"

namespace suspopt::cli {

// Adds --targets (a CSV of curves, into *curves_csv) and --gradient (CRITERION=RATE items, into
// *gradients) to `cmd`.
void AddTargetOptions(CLI::App* cmd, std::string* curves_csv, std::vector<std::string>* gradients);

// "CRITERION=NUMBER" with a known criterion and a finite decimal number; nothing otherwise.
std::optional<std::pair<Criterion, double>> ParseCriterionValue(const std::string& item);

// CRITERION=NUMBER items of `option`, each criterion at most once and each number `plausible`.
// Throws UsageError naming `option`, what is `expected` and the first bad item.
std::vector<std::pair<Criterion, double>> ParseCriterionValues(
    const std::string& option, const std::vector<std::string>& items, const std::string& expected,
    const std::function<bool(double)>& plausible);

// --gradient items (CRITERION=RATE, |RATE| ≤ 1000 per mm of travel).
std::vector<std::pair<Criterion, double>> ParseGradients(const std::vector<std::string>& items);

// The targets of a run: the curves of `curves_csv` (when given) or else the synthesis block's
// scaled curves, with each gradient target replacing its criterion's. Throws InputError when
// there is nothing to target (no file, no synthesis block and no gradient) and where
// TargetsFromCurves / TargetsFromSynthesis / TargetsFromGradients do.
std::vector<CriterionTarget> RunTargets(const Mechanism& mechanism, const std::string& curves_csv,
                                        const std::vector<std::pair<Criterion, double>>& gradients,
                                        const std::string& mechanism_path);

}  // namespace suspopt::cli
