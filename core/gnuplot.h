// Running gnuplot (Debian gnuplot-nox) on a script, for the plots of the reports.
#pragma once

#include <string>

namespace suspopt {

// `text` as a gnuplot single-quoted string ('' stands for ').
std::string GnuplotString(const std::string& text);

// Runs `gnuplot SCRIPT`. Throws InputError with gnuplot's output when it cannot be started or
// fails.
void RunGnuplot(const std::string& script_path);

}  // namespace suspopt
