// Checks of option values shared by every command: numbers and output paths.
#pragma once

#include <CLI/CLI.hpp>
#include <string>
#include <string_view>
#include <vector>

#include "core/common/error.h"

namespace suspopt::cli {

// Reads all of `text` as a finite decimal number (std::from_chars: no hexadecimal, no locale, no
// leading '+' or spaces); false otherwise.
bool ParseDecimal(std::string_view text, double* value);

// A CLI11 validator: the value reads as a finite decimal number (ParseDecimal: not 0x1, not
// "nan") with `min` < value ≤ `max` (or `min` ≤ value when `min_inclusive`). CLI11's own
// PositiveNumber and Range let NaN and hexadecimal through.
CLI::Validator FiniteNumber(double min, double max, bool min_inclusive = false);

// A CLI11 validator for FROM:TO:STEP (apps/travel_option.h).
CLI::Validator TravelValue();

// Refuses (UsageError, exit 2) outputs that are empty, hold control characters, name the same
// file as one of `inputs` or as another output (compared by file identity where both exist,
// else by their absolute, normalised paths); and (OutputError, exit 1) an output that cannot be
// written (core/io/output_file.h CheckOutputPath: a directory, a read-only file, ...). Outputs of
// kind kDirectories (`bench --out`) are directories and are checked for collisions only.
enum class OutputKind { kFiles, kDirectories };
void CheckOutputPaths(const std::vector<std::string>& inputs,
                      const std::vector<std::string>& outputs,
                      OutputKind kind = OutputKind::kFiles);

// Adds `name` to `cmd`: a comma-separated list into *items (given several times, the lists add
// up). Unlike CLI11's delimiter, which drops empty items, it refuses an empty item (two commas in
// a row, a comma at an end), an item given twice, and, when `known` is not empty, an item not in
// it; each is a usage error (exit 2) naming the option. The help shows *items as the default.
CLI::Option* AddListOption(CLI::App* cmd, const std::string& name, std::vector<std::string>* items,
                           const std::string& help, std::vector<std::string> known = {});

// The options of `names` given on `cmd`, in that order (for a command's check of what applies).
std::vector<std::string> GivenOptions(const CLI::App& cmd, const std::vector<std::string>& names);

// The option that sets a use case's spec field (SpecError::field): "--" and the field's last
// component with '-' for '_' ("polish_iterations" → --polish-iterations), but for the fields
// whose option is spelt otherwise ("design.targets" → --target).
std::string OptionOf(const SpecError& error);

// The stem of a --plot path: FILE.svg and FILE.png give FILE, anything else is the stem itself.
std::string PlotStem(const std::string& path);

}  // namespace suspopt::cli
