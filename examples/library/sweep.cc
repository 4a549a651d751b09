// Loads a mechanism, sweeps its travel (the paper's Newton sweep) and prints the largest variation
// of each of the paper's four criteria (docs/conventions.md signs them). Built from the kinematics
// and io components alone: it needs neither Ceres, Ipopt, NLopt nor pagmo.
//
//   sweep MECHANISM.yaml
#include <suspopt/core/common/error.h>
#include <suspopt/core/io/mechanism_file.h>
#include <suspopt/core/kinematics/geometry.h>
#include <suspopt/core/kinematics/kinematic_functions.h>
#include <suspopt/core/kinematics/newton_sweep.h>

#include <iostream>

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: sweep MECHANISM.yaml\n";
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
    // The curves' angles are radians (kinematic_functions.h); people read degrees.
    using suspopt::kDegPerRad;
    using suspopt::MaxAbsVariation;
    std::cout << mechanism.name() << ": " << curves.size() << " positions, max |d_track| "
              << MaxAbsVariation(curves.d_track) << " mm, max |d_wheelbase| "
              << MaxAbsVariation(curves.d_wheelbase) << " mm, max |d_toe| "
              << kDegPerRad * MaxAbsVariation(curves.d_toe) << " deg, max |d_camber| "
              << kDegPerRad * MaxAbsVariation(curves.d_camber) << " deg\n";
    return 0;
  } catch (const suspopt::Error& e) {
    std::cerr << e.what() << "\n";
    return 1;
  }
}
