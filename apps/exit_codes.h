// Exit status of the suspopt command line tool.
#pragma once

namespace suspopt::cli {

inline constexpr int kSuccess = 0;
inline constexpr int kInputError = 1;       // bad input file, or an output that cannot be written
inline constexpr int kUsageError = 2;       // bad command line: option value, colliding outputs
inline constexpr int kIncompleteSweep = 3;  // the mechanism cannot assemble over the whole travel
inline constexpr int kSolverFailure = 4;    // a synthesis solve failed
inline constexpr int kRunFailed = 5;        // a benchmark run failed
inline constexpr int kStudyRegressed = 6;   // bench compare: solved problems or quality lost

}  // namespace suspopt::cli
