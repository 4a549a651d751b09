add_library(suspopt_problems STATIC
  hs_problems.cc
  joint_fit_problem.cc
  mechanism_synthesis.cc
  nist_dataset.cc
  nist_problem.cc)
add_library(suspopt::problems ALIAS suspopt_problems)
set_target_properties(suspopt_problems PROPERTIES EXPORT_NAME problems POSITION_INDEPENDENT_CODE ON)
target_link_libraries(suspopt_problems PUBLIC suspopt_core)
suspopt_strict_warnings(suspopt_problems)
install(DIRECTORY ./ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/suspopt/problems FILES_MATCHING PATTERN "*.h")
