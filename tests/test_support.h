// Helpers shared by the test suites.
#pragma once

#include <string>
#include <vector>

#include "core/mechanism.h"
#include "core/mechanism_file.h"

namespace suspopt::testing {

inline std::string ExamplePath(const std::string& file) {
  return std::string(SUSPOPT_EXAMPLES_DIR) + "/" + file;
}

inline Mechanism LoadExample(const std::string& file) { return LoadMechanism(ExamplePath(file)); }

inline const std::vector<std::string>& ExampleFiles() {
  static const std::vector<std::string> files = {
      "paper_3link_rear.yaml",  "double_wishbone_front.yaml", "five_link_rear.yaml",
      "trailing_arm_rear.yaml", "sr_wishbone_front.yaml",     "parallelogram_wishbone.yaml"};
  return files;
}

}  // namespace suspopt::testing
