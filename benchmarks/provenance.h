// Where a benchmark study comes from: software, machine, date, command line and solver options.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "core/opt/solver.h"

namespace suspopt::bench {

// {"suspopt": {"version", "commit", "build_type"}, "libraries": {ceres, ipopt, nlopt, eigen},
//  "compiler", "machine": {"cpu", "cores", "host"}, "date" (UTC, ISO 8601), "command_line",
//  "data_dir", "solvers": {name: options}}. The CPU is /proc/cpuinfo's model name ("unknown"
// where there is none). Never throws for a missing system fact.
nlohmann::json Provenance(const std::vector<const Solver*>& solvers,
                          const std::vector<std::string>& command_line,
                          const std::string& data_dir);

// "suspopt VERSION (commit COMMIT, BUILD_TYPE build)": what `suspopt --version` prints.
std::string VersionLine();

// This process's arguments, from /proc/self/cmdline (empty where there is none).
std::vector<std::string> ProcessCommandLine();

}  // namespace suspopt::bench
