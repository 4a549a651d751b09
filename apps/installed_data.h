// Where the command line finds its reference data and example mechanisms by default.
#pragma once

#include <string>

namespace suspopt::cli {

// The installed copy when this executable runs from an install prefix (PREFIX/bin/suspopt with
// PREFIX/share/suspopt/data, resp. .../examples, next to it), else the source tree it was built
// from. --data and --examples override both.
std::string DefaultDataDir();
std::string DefaultExamplesDir();

// The HTML report's page template (web/report.html with its scripts bundled): the installed
// PREFIX/share/suspopt/web/report.html, else the build tree's; empty when neither exists (the
// build found no npm).
std::string DefaultReportTemplate();

}  // namespace suspopt::cli
