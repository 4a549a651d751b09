suspopt_library(suspopt_problems problems
  axle_design_objectives.cc
  axle_design_problem.cc
  central_difference_problem.cc
  criterion_target.cc
  joint_fit_problem.cc
  line_fit_problem.cc
  design_objectives.cc
  design_targets.cc
  rms_bounded_problem.cc
  robust_loss.cc
  simultaneous_mechanism_problem.cc
  whole_mechanism_problem.cc
  whole_mechanism_solve.cc
  mechanism_synthesis.cc)
target_link_libraries(suspopt_problems PUBLIC suspopt_core PRIVATE Ceres::ceres)

# The reference problem collections of the benchmark suites (NIST StRD, Hock-Schittkowski,
# More-Garbow-Hillstrom): test problems, not suspension design.
add_subdirectory(testsets)
