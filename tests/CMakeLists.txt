find_package(GTest REQUIRED)
include(GoogleTest)

add_library(suspopt_test_support INTERFACE)
target_compile_definitions(suspopt_test_support INTERFACE
  SUSPOPT_EXAMPLES_DIR="${PROJECT_SOURCE_DIR}/examples"
  SUSPOPT_DATA_DIR="${PROJECT_SOURCE_DIR}/problems/data"
  SUSPOPT_CLI="$<TARGET_FILE:suspopt_cli>")
target_include_directories(suspopt_test_support INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})

# One executable per unit under test: tests/<unit>_test.cc, linked with the libraries listed;
# FILTER: a --gtest_filter for the tests to register (all by default).
function(suspopt_add_test name)
  cmake_parse_arguments(ARG "" "FILTER" "" ${ARGN})
  add_executable(${name} ${name}.cc)
  target_link_libraries(${name} PRIVATE ${ARG_UNPARSED_ARGUMENTS} suspopt_test_support
                        GTest::gtest_main)
  suspopt_strict_warnings(${name})
  if(NOT ARG_FILTER)
    set(ARG_FILTER "*")
  endif()
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 TEST_FILTER "${ARG_FILTER}"
                       PROPERTIES TIMEOUT 300)
endfunction()

suspopt_add_test(carrier_frame_test suspopt_core)
suspopt_add_test(constraint_equations_test suspopt_core)
suspopt_add_test(frame_convention_test suspopt_core)
suspopt_add_test(kinematic_functions_test suspopt_core)
suspopt_add_test(mechanism_file_test suspopt_core)
suspopt_add_test(newton_sweep_test suspopt_core)
suspopt_add_test(rocker_test suspopt_core)
suspopt_add_test(travel_grid_test suspopt_core)
suspopt_add_test(cli_analyze_test suspopt_core)
add_dependencies(cli_analyze_test suspopt_cli)

# The installed package works from a prefix: install, then build examples/consumer against it.
add_test(NAME install_and_find_package
         COMMAND ${CMAKE_COMMAND} -DSOURCE=${PROJECT_SOURCE_DIR} -DBUILD=${PROJECT_BINARY_DIR}
                 -DWORK=${CMAKE_CURRENT_BINARY_DIR}/install_test -DSANITIZE=${SUSPOPT_SANITIZE} -P
                 ${CMAKE_CURRENT_SOURCE_DIR}/install_and_find_package.cmake)
set_tests_properties(install_and_find_package PROPERTIES TIMEOUT 600)

# Tests written in Python run with Debian's python3 (its python3-jsonschema and python3-yaml, which
# scripts/setup installs), not whichever python3 comes first on the PATH.
find_program(SUSPOPT_SYSTEM_PYTHON python3 PATHS /usr/bin NO_DEFAULT_PATH REQUIRED)
add_test(NAME mechanism_schema
         COMMAND ${SUSPOPT_SYSTEM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/python/mechanism_schema_test.py)
# Every command README.md and docs/ show, with its output where they show it. Release only: it
# checks the documents, not the code (which the sanitizer tree checks otherwise), and runs the
# commands at their real size.
if(NOT SUSPOPT_SANITIZE)
  add_test(NAME docs_commands
           COMMAND ${SUSPOPT_SYSTEM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/python/docs_commands_test.py)
  set_tests_properties(docs_commands PROPERTIES ENVIRONMENT "SUSPOPT_BUILD_DIR=${PROJECT_BINARY_DIR}"
                       TIMEOUT 1200)
endif()

suspopt_add_test(imposed_trajectory_test suspopt_core)
suspopt_add_test(joint_fit_problem_test suspopt_problems)
suspopt_add_test(linearized_least_squares_test suspopt_problems suspopt_solvers)
suspopt_add_test(ceres_solver_test suspopt_problems suspopt_solvers)
suspopt_add_test(ipopt_solver_test suspopt_problems suspopt_solvers)
suspopt_add_test(mechanism_synthesis_test suspopt_problems suspopt_solvers)
suspopt_add_test(cli_synthesize_test suspopt_core)
add_dependencies(cli_synthesize_test suspopt_cli)
suspopt_add_test(cli_optimize_test suspopt_core)
add_dependencies(cli_optimize_test suspopt_cli)
suspopt_add_test(cli_pareto_test suspopt_problems)
add_dependencies(cli_pareto_test suspopt_cli)
suspopt_add_test(nist_problem_test suspopt_testsets)
suspopt_add_test(hs_problems_test suspopt_problems suspopt_solvers suspopt_testsets)
suspopt_add_test(nlopt_solver_test suspopt_problems suspopt_solvers)
suspopt_add_test(portfolio_solver_test suspopt_problems suspopt_solvers)
suspopt_add_test(harness_test suspopt_bench)
suspopt_add_test(suite_test suspopt_bench)
suspopt_add_test(bench_report_test suspopt_bench)
suspopt_add_test(study_test suspopt_bench)
suspopt_add_test(cli_bench_test suspopt_core)
add_dependencies(cli_bench_test suspopt_cli)
suspopt_add_test(isolated_solver_test suspopt_problems suspopt_solvers)
suspopt_add_test(cli_robustness_test suspopt_core)
add_dependencies(cli_robustness_test suspopt_cli)
suspopt_add_test(cli_study_robustness_test suspopt_core)
add_dependencies(cli_study_robustness_test suspopt_cli)
suspopt_add_test(cli_registry_test suspopt_cli_lib)
suspopt_add_test(cli_sign_convention_test suspopt_core)
add_dependencies(cli_sign_convention_test suspopt_cli)
suspopt_add_test(names_test suspopt_core)
suspopt_add_test(output_file_test suspopt_core)
suspopt_add_test(gnuplot_test suspopt_core)
suspopt_add_test(nist_dataset_test suspopt_testsets)
suspopt_add_test(child_process_test suspopt_problems suspopt_solvers)
suspopt_add_test(channel_test suspopt_core)
suspopt_add_test(ackermann_test suspopt_core)
suspopt_add_test(pose_sensitivity_test suspopt_core)
suspopt_add_test(criterion_test suspopt_core)
suspopt_add_test(whole_mechanism_problem_test suspopt_problems suspopt_problems suspopt_solvers)
suspopt_add_test(design_objectives_test suspopt_problems)
suspopt_add_test(rms_bounded_problem_test suspopt_problems)
# The front's quality against the gradient solvers' single-criterion optima (Release only, as the
# baseline comparison below: what it checks is numerical, which the sanitizers do not change, and
# it takes 8 s in Release and 220 s under ASan; the other tests run the same code).
if(SUSPOPT_SANITIZE)
  suspopt_add_test(pareto_search_test suspopt_problems suspopt_solvers FILTER "-*FrontHoldsTheSingleCriterionOptima*")
else()
  suspopt_add_test(pareto_search_test suspopt_problems suspopt_solvers)
endif()
suspopt_add_test(robust_loss_test suspopt_problems)
suspopt_add_test(csv_table_test suspopt_core)
suspopt_add_test(solver_test suspopt_problems suspopt_solvers)
suspopt_add_test(counting_problem_test suspopt_core)
suspopt_add_test(first_order_error_test suspopt_opt)
suspopt_add_test(autodiff_problem_test suspopt_problems suspopt_solvers)
suspopt_add_test(analyze_test suspopt_usecases)
suspopt_add_test(optimize_test suspopt_usecases)
suspopt_add_test(pareto_study_test suspopt_usecases)
suspopt_add_test(data_profile_test suspopt_bench)
suspopt_add_test(bench_compare_test suspopt_bench)
# Quality against the committed baseline study (Release only: the sanitizers change nothing a
# quality comparison would see, and would quadruple the study's time).
if(NOT SUSPOPT_SANITIZE)
  add_test(NAME bench_baseline_nist_hs
           COMMAND ${CMAKE_COMMAND} -DCLI=$<TARGET_FILE:suspopt_cli>
                   -DBASELINE=${PROJECT_SOURCE_DIR}/benchmarks/baseline/nist-hs
                   -DWORK=${CMAKE_CURRENT_BINARY_DIR}/bench_baseline_study
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/bench_baseline.cmake)
  set_tests_properties(bench_baseline_nist_hs PROPERTIES TIMEOUT 600)
endif()
suspopt_add_test(mgh_problems_test suspopt_problems suspopt_solvers suspopt_testsets)
if(SUSPOPT_WITH_MPI)
  suspopt_add_test(cli_bench_mpi_test suspopt_core)
  add_dependencies(cli_bench_mpi_test suspopt_cli)
  target_compile_definitions(cli_bench_mpi_test PRIVATE SUSPOPT_MPIEXEC="${SUSPOPT_MPIEXEC}")
endif()
