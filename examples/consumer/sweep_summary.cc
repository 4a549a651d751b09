// Loads a mechanism, sweeps its travel and prints the largest variation of each criterion.
#include <suspopt/core/common/error.h>
#include <suspopt/core/io/mechanism_file.h>
#include <suspopt/core/kinematics/kinematic_functions.h>
#include <suspopt/core/kinematics/newton_sweep.h>

#include <algorithm>
#include <cmath>
#include <iostream>

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: sweep_summary MECHANISM.yaml\n";
    return 2;
  }
  try {
    const suspopt::Mechanism mechanism = suspopt::LoadMechanism(argv[1]);
    suspopt::SweepData sweep(suspopt::TravelGrid::FromRange(mechanism.description().travel));
    suspopt::RunSweep(mechanism, {}, sweep);
    if (!sweep.complete()) {
      std::cerr << sweep.Describe() << "\n";
      return 3;
    }
    const suspopt::KinematicCurves curves = suspopt::ComputeKinematicCurves(mechanism, sweep);
    const auto max_abs = [](const std::vector<double>& v) {
      double m = 0.0;
      for (double x : v) m = std::max(m, std::abs(x));
      return m;
    };
    std::cout << mechanism.name() << ": " << curves.size() << " positions, max |d_track| "
              << max_abs(curves.d_track) << " mm, max |d_wheelbase| " << max_abs(curves.d_wheelbase)
              << " mm\n";
    return 0;
  } catch (const suspopt::InputError& e) {
    std::cerr << e.what() << "\n";
    return 1;
  }
}
