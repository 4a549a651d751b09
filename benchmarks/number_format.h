// How the harness writes numbers: into a JSON record, where NaN and infinity are not numbers, and
// into its text and Markdown reports.
#pragma once

#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <string>

namespace suspopt::bench {

// `v` as a JSON number, null when it is not finite (JSON has no NaN or infinity).
inline nlohmann::json JsonNumber(double v) {
  return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json();
}

// `v` through one printf conversion (`format`, e.g. "%.3g"); at most 63 characters.
inline std::string Formatted(double v, const char* format) {
  char text[64];
  std::snprintf(text, sizeof text, format, v);
  return text;
}

}  // namespace suspopt::bench
