// Checks of keyword arguments that the command line checks as options (apps/option_checks.h), so
// that a call from Python is refused where the command is, each message naming the keyword.
#pragma once

#include <string>
#include <vector>

namespace suspopt::python {

// A list keyword (solvers=, targets=, vary=, objectives=): InputError "KEYWORD: 'X' given twice"
// for a repeated item, and "KEYWORD is empty: ..." when `required` and the list is empty.
void CheckItems(const std::vector<std::string>& items, const std::string& keyword, bool required);

// A path argument, returned as is: ValueError "embedded null byte" (as Python's open() raises)
// for one that holds a NUL, which the file system would cut there.
const std::string& CheckedPath(const std::string& path);
std::vector<std::string> CheckedPaths(const std::vector<std::string>& paths);

}  // namespace suspopt::python
