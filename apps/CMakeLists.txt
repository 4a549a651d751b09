# The commands as a library (apps/cli.h), so that tests run them in process; the executable is
# main.cc alone.
add_library(suspopt_cli_lib STATIC
  analyze_axle.cc
  analyze_command.cc
  axle_options.cc
  bench_command.cc
  bench_study.cc
  constraint_options.cc
  criteria_plot.cc
  fit_options.cc
  identify_command.cc
  import_command.cc
  front_plot.cc
  installed_data.cc
  mpi_job.cc
  axle_plot.cc
  curve_plot.cc
  optimize_axle_command.cc
  optimize_command.cc
  optimize_outputs.cc
  optimize_plot.cc
  option_checks.cc
  pareto_command.cc
  pareto_outputs.cc
  pareto_runs.cc
  plot_files.cc
  progress_line.cc
  report_command.cc
  synthesize_command.cc
  target_options.cc
  travel_option.cc
  cli.cc)
target_link_libraries(suspopt_cli_lib PUBLIC suspopt_usecases suspopt_bench CLI11::CLI11 nlohmann_json::nlohmann_json)
suspopt_strict_warnings(suspopt_cli_lib)
suspopt_unity_build(suspopt_cli_lib)
add_executable(suspopt_cli main.cc)
set_target_properties(suspopt_cli PROPERTIES OUTPUT_NAME suspopt)
target_link_libraries(suspopt_cli PRIVATE suspopt_cli_lib)
suspopt_strict_warnings(suspopt_cli)
install(TARGETS suspopt_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
target_compile_definitions(suspopt_cli_lib PRIVATE
  SUSPOPT_SOURCE_DATA_DIR="${PROJECT_SOURCE_DIR}/problems/data"
  SUSPOPT_SOURCE_EXAMPLES_DIR="${PROJECT_SOURCE_DIR}/examples"
  SUSPOPT_BUILD_WEB_DIR="${PROJECT_BINARY_DIR}/web")

# A study over the processes of an MPI job (mpirun -np N suspopt bench ...). Not in the sanitizer
# and fuzz trees: Open MPI's own allocations at exit would read as leaks there.
find_package(MPI COMPONENTS CXX QUIET)
if(MPI_CXX_FOUND AND NOT SUSPOPT_SANITIZE AND NOT SUSPOPT_FUZZ)
  target_link_libraries(suspopt_cli_lib PUBLIC MPI::MPI_CXX)
  target_compile_definitions(suspopt_cli_lib PRIVATE SUSPOPT_WITH_MPI)
  set(SUSPOPT_WITH_MPI ON PARENT_SCOPE)
  set(SUSPOPT_MPIEXEC "${MPIEXEC_EXECUTABLE}" PARENT_SCOPE)
endif()
