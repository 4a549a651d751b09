// Drawing plots with gnuplot (Debian gnuplot-nox), without a shell and without file paths in the
// script: the script comes in on gnuplot's standard input with its data as inline datablocks, and
// the image comes back on its standard output, so that the caller writes it with the checks of
// WriteOutputFile.
#pragma once

#include <string>
#include <string_view>

#include "core/common/error.h"

namespace suspopt {

// `text` as a gnuplot single-quoted string literal ('' stands for '; no other escapes exist in
// single quotes, so nothing in it is evaluated). Control characters, which would end the
// command's line, become '?'.
std::string GnuplotString(std::string_view text);

// `text` for a label of an enhanced-text terminal, as a single-quoted literal: the characters
// that enhanced text interprets (^ _ @ & ~ { } \) are escaped, so a name shows as written.
std::string GnuplotLabel(std::string_view text);

// Runs gnuplot on `script` (which sets a terminal and no output) and returns what it drew. Throws
// InputError with gnuplot's messages when it cannot be started, fails, draws nothing, or runs
// longer than `time_limit_s`. gnuplot is killed if this process dies.
std::string RenderGnuplot(std::string_view script, double time_limit_s = 120.0);

}  // namespace suspopt
