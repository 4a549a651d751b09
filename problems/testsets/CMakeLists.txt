suspopt_library(suspopt_testsets testsets
  hs_problems.cc
  mgh_problems.cc
  nist_dataset.cc
  nist_problem.cc)
target_link_libraries(suspopt_testsets PUBLIC suspopt_opt suspopt_io)
# The sanitizer tree compiles the HS and MGH functions without instrumentation: they are formulas
# by constant subscripts, through nested automatic differentiation, whose values and derivatives
# the tests check against the published minima and against differences; instrumented,
# hs_problems.cc alone took 170 s of the tree's build (65 s without). The code that calls them,
# and the NIST reader, stay instrumented.
if(SUSPOPT_SANITIZE)
  set_source_files_properties(hs_problems.cc mgh_problems.cc PROPERTIES COMPILE_OPTIONS
                              -fno-sanitize=all)
endif()
