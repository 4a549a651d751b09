suspopt_library(suspopt_testsets testsets
  hs_problems.cc
  large_problems.cc
  mgh_problems.cc
  nist_dataset.cc
  nist_problem.cc)
target_link_libraries(suspopt_testsets PUBLIC suspopt_opt suspopt_io)
