// Helpers shared by the test suites.
#pragma once

#include <string>
#include <vector>

#include "core/io/mechanism_file.h"
#include "core/kinematics/mechanism.h"
#include "core/kinematics/newton_sweep.h"

namespace suspopt::testing {

// An axle sweep table (travel_mm_left) of `rows` rows, all at the design position.
inline std::string DesignRows(std::size_t rows) {
  std::string text = "travel_mm_left\n";
  text.reserve(text.size() + 2 * rows);
  for (std::size_t k = 0; k < rows; ++k) text += "0\n";
  return text;
}

inline std::string ExamplePath(const std::string& file) {
  return std::string(SUSPOPT_EXAMPLES_DIR) + "/" + file;
}

inline Mechanism LoadExample(const std::string& file) { return LoadMechanism(ExamplePath(file)); }

inline const std::vector<std::string>& ExampleFiles() {
  static const std::vector<std::string> files = {
      "paper_3link_rear.yaml",  "double_wishbone_front.yaml", "five_link_rear.yaml",
      "trailing_arm_rear.yaml", "sr_wishbone_front.yaml",     "parallelogram_wishbone.yaml",
      "mcpherson_front.yaml"};
  return files;
}

// The examples the analysis tests check: ExampleFiles() and the corners whose extra bodies do not
// change the carrier's motion (pushrod_front.yaml is double_wishbone_front.yaml with a rocker),
// which the synthesis and optimisation tests would only repeat.
inline const std::vector<std::string>& AnalysisExampleFiles() {
  static const std::vector<std::string> files = [] {
    std::vector<std::string> all = ExampleFiles();
    all.push_back("pushrod_front.yaml");
    return all;
  }();
  return files;
}

// The axle examples (docs/axles.md): files with an axle block, read with LoadAxle.
inline const std::vector<std::string>& AxleExampleFiles() {
  static const std::vector<std::string> files = {"pushrod_axle.yaml", "pullrod_axle.yaml",
                                                 "mcpherson_axle.yaml"};
  return files;
}

// Newton options for central-difference references: converged to 1e-12 mm, a fresh
// factorisation at every iteration.
inline NewtonOptions TightNewtonOptions() {
  NewtonOptions tight;
  tight.tolerance_mm = 1e-12;
  tight.refactor_above_mm = 0.0;
  return tight;
}

}  // namespace suspopt::testing
