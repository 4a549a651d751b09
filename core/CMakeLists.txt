add_library(suspopt_core STATIC
  carrier_frame.cc
  constraint_equations.cc
  curves_output.cc
  imposed_trajectory.cc
  frame_convention.cc
  kinematic_functions.cc
  link.cc
  mechanism.cc
  mechanism_file.cc
  newton_sweep.cc
  problem.cc
  solver.cc
  travel_grid.cc)
add_library(suspopt::core ALIAS suspopt_core)
set_target_properties(suspopt_core PROPERTIES EXPORT_NAME core POSITION_INDEPENDENT_CODE ON)
target_include_directories(suspopt_core PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/suspopt>)
target_link_libraries(suspopt_core PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json
                                   PRIVATE yaml-cpp)
suspopt_strict_warnings(suspopt_core)
install(DIRECTORY ./ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/suspopt/core FILES_MATCHING PATTERN "*.h")
