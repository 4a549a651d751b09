// The versions of the libraries the solvers are built on, for the provenance of a study.
#pragma once

#include <nlohmann/json.hpp>

namespace suspopt {

// {"ceres": "2.1.0", "ipopt": "3.11.9", "nlopt": "2.7.1", "eigen": "3.4.0"}: Ceres, Ipopt and
// Eigen as compiled against, NLopt as linked (nlopt::version).
nlohmann::json SolverLibraryVersions();

}  // namespace suspopt
