suspopt_library(suspopt_testsets testsets
  hs_problems.cc
  large_problems.cc
  mgh_problems.cc
  nist_dataset.cc
  nist_problem.cc)
# File by file: its three large sources instantiate different templates (nested AutoDiffScalars),
# so a batch shares nothing and only serialises them (measured: 172 s batched, 141 s apart).
set_target_properties(suspopt_testsets PROPERTIES UNITY_BUILD OFF)
target_link_libraries(suspopt_testsets PUBLIC suspopt_opt suspopt_io)
