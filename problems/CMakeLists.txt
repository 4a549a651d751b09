suspopt_library(suspopt_problems problems
  hs_problems.cc
  joint_fit_problem.cc
  line_fit_problem.cc
  design_objectives.cc
  design_targets.cc
  rms_bounded_problem.cc
  robust_loss.cc
  whole_mechanism_problem.cc
  mechanism_synthesis.cc
  mgh_problems.cc
  nist_dataset.cc
  nist_problem.cc)
target_link_libraries(suspopt_problems PUBLIC suspopt_core)
