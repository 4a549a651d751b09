#include "solvers/library_versions.h"

#include <IpoptConfig.h>
#include <ceres/version.h>

#include <Eigen/Core>
#include <nlopt.hpp>
#include <string>

namespace suspopt {

nlohmann::json SolverLibraryVersions() {
  int major = 0, minor = 0, bugfix = 0;
  nlopt::version(major, minor, bugfix);
  return {
      {"ceres", CERES_VERSION_STRING},
      {"ipopt", IPOPT_VERSION},
      {"nlopt", std::to_string(major) + "." + std::to_string(minor) + "." + std::to_string(bugfix)},
      {"eigen", std::to_string(EIGEN_WORLD_VERSION) + "." + std::to_string(EIGEN_MAJOR_VERSION) +
                    "." + std::to_string(EIGEN_MINOR_VERSION)}};
}

}  // namespace suspopt
