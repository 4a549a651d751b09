// Where the command line finds its reference data and example mechanisms by default.
#pragma once

#include <string>

namespace suspopt::cli {

// The installed copy when this executable runs from an install prefix (PREFIX/bin/suspopt with
// PREFIX/share/suspopt/data, resp. .../examples, next to it), else the source tree it was built
// from. --data and --examples override both.
std::string DefaultDataDir();
std::string DefaultExamplesDir();

}  // namespace suspopt::cli
