#include "apps/progress_line.h"

#include <unistd.h>

#include <cstdlib>
#include <iostream>

namespace suspopt::cli {

ProgressLine::ProgressLine(bool enabled)
    : enabled_(enabled && isatty(STDERR_FILENO) == 1), started_(std::chrono::steady_clock::now()) {
  if (const char* delay = std::getenv("SUSPOPT_PROGRESS_DELAY_S")) {
    char* end = nullptr;
    const double seconds = std::strtod(delay, &end);
    if (end != delay && *end == '\0' && seconds >= 0.0 && seconds < 1e6) delay_s_ = seconds;
  }
}

void ProgressLine::Show(const std::string& text) {
  using Seconds = std::chrono::duration<double>;
  if (!enabled_ || Seconds(std::chrono::steady_clock::now() - started_).count() < delay_s_) return;
  std::cerr << "\r\033[K" << text << std::flush;
  shown_ = true;
}

void ProgressLine::Clear() {
  if (shown_) std::cerr << "\r\033[K" << std::flush;
  shown_ = false;
}

}  // namespace suspopt::cli
