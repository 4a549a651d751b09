// `suspopt analyze`'s options as typed and its axle run (apps/analyze_command.h).
#pragma once

#include <string>
#include <vector>

#include "core/kinematics/newton_sweep.h"

namespace suspopt::cli {

struct AnalyzeOptions {
  std::string mechanism;
  std::string travel;
  bool travel_given = false;
  std::string rack;
  bool rack_given = false;
  std::string sweep;
  std::string roll;
  std::string out;
  std::string plot;
  double every_mm = 10.0;
  std::string predictor = "cubic";
  double tolerance_mm = 1e-10;
  bool quiet = false;
};

// Every output of `options`: --out and the plot's files.
std::vector<std::string> OutputsOf(const AnalyzeOptions& options);

// `analyze AXLE --sweep KIND|FILE.csv`: both corners along the axle's path. The inputs checked
// against the outputs are the axle's files and a sweep table. Returns the exit code.
int RunAxleAnalysis(const AnalyzeOptions& options, const NewtonOptions& newton);

}  // namespace suspopt::cli
