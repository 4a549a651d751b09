// A transient line on stderr saying what a long run is doing, shown once the run is past a second
// (or SUSPOPT_PROGRESS_DELAY_S seconds) and only when stderr is a terminal (never in a pipe or a
// log); each Show replaces the line, Clear removes it.
#pragma once

#include <chrono>
#include <string>

namespace suspopt::cli {

class ProgressLine {
 public:
  explicit ProgressLine(bool enabled);
  void Show(const std::string& text);
  void Clear();

 private:
  bool enabled_;
  double delay_s_ = 1.0;
  bool shown_ = false;
  std::chrono::steady_clock::time_point started_;
};

}  // namespace suspopt::cli
