// The whole-mechanism optimisation as a library call (docs/library.md "Use cases"): ask the
// front double wishbone for a camber gain of −0.02 deg per mm of travel, hold the other
// criteria at their initial curves, and print what `suspopt optimize` prints.
//
//   optimize MECHANISM.yaml
#include <suspopt/core/common/error.h>
#include <suspopt/core/io/mechanism_file.h>
#include <suspopt/core/kinematics/criterion.h>
#include <suspopt/usecases/optimize.h>

#include <iostream>

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: optimize MECHANISM.yaml\n";
    return 2;
  }
  try {
    const suspopt::Mechanism mechanism = suspopt::LoadMechanism(argv[1]);
    suspopt::OptimizeSpec spec;
    spec.solvers = {"ceres"};
    spec.targets.gradients = {{*suspopt::FindCriterion("camber"), -0.02}};
    spec.mechanism_path = argv[1];
    const suspopt::OptimizeResult result = suspopt::Optimize(mechanism, spec);
    if (result.status == suspopt::OptimizeStatus::kNoDesign) return 4;
    std::cout << suspopt::OptimizeTable(result, spec);
    return result.status == suspopt::OptimizeStatus::kConverged ? 0 : 4;
  } catch (const suspopt::Error& e) {
    std::cerr << e.what() << "\n";
    return 1;
  }
}
