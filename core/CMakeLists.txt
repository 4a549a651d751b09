suspopt_library(suspopt_core core
  ackermann.cc
  carrier_frame.cc
  channel.cc
  constraint_equations.cc
  criterion.cc
  counting_problem.cc
  csv.cc
  csv_table.cc
  curves_output.cc
  forked_child.cc
  frame_convention.cc
  gnuplot.cc
  imposed_trajectory.cc
  input_file.cc
  kinematic_functions.cc
  link.cc
  mechanism.cc
  mechanism_file.cc
  memory_limit.cc
  names.cc
  newton_sweep.cc
  output_file.cc
  pose_sensitivity.cc
  problem.cc
  solver.cc
  text_table.cc
  travel_grid.cc
  utf8.cc)
target_include_directories(suspopt_core PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/suspopt>)
target_link_libraries(suspopt_core PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json
                                   PRIVATE yaml-cpp ${SUSPOPT_CSV_LIBRARY})
target_include_directories(suspopt_core PRIVATE ${SUSPOPT_CSV_INCLUDE_DIR})
