# The use cases as library calls (docs/library.md "Use cases"): what the commands run, for
# programs that link the library.
suspopt_library(suspopt_usecases usecases
  analyze.cc
  axle_pareto_study.cc
  envelopes.cc
  html_report.cc
  identify.cc
  import_mechanism.cc
  mechanism_scene.cc
  optimize.cc
  optimize_axle.cc
  pareto_study.cc
  result_record.cc)
target_link_libraries(suspopt_usecases PUBLIC suspopt_problems suspopt_solvers)
