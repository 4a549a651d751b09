find_package(GTest REQUIRED)
include(GoogleTest)

add_library(suspopt_test_support INTERFACE)
target_compile_definitions(suspopt_test_support INTERFACE
  SUSPOPT_EXAMPLES_DIR="${PROJECT_SOURCE_DIR}/examples"
  SUSPOPT_DATA_DIR="${PROJECT_SOURCE_DIR}/problems/data"
  SUSPOPT_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
  SUSPOPT_CLI="$<TARGET_FILE:suspopt_cli>")
target_include_directories(suspopt_test_support INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})

# The tests' own code at -O1: what it checks runs in the libraries, built as the tree is; the
# tests' compilation is the larger part of a cold build (measured: cli_report_test.cc 22.6 s at
# -O3, 15.3 s at -O1). At -O1 GCC 12 takes Eigen's copy of an empty dynamic vector for a read of
# uninitialised memory, and std::string's inlined copies (seen through the precompiled header) for
# out-of-bounds ones (false positives it does not raise at -O3): those
# warnings are off here.
set(SUSPOPT_TEST_COMPILE_OPTIONS -O1 -Wno-maybe-uninitialized -Wno-array-bounds -Wno-restrict
    -Wno-stringop-overflow)

# The headers most tests include, parsed once (measured on this machine: axle_design_test.cc took
# 11.6 s to compile alone, 5.7 s on the precompiled header). Every test reuses this target's, so
# it is built with the tests' own flags; a test's headers beyond it are read as usual.
add_library(suspopt_test_pch OBJECT test_pch.cc)
target_link_libraries(suspopt_test_pch PRIVATE suspopt_core suspopt_test_support GTest::gtest
                      nlohmann_json::nlohmann_json)
target_compile_options(suspopt_test_pch PRIVATE ${SUSPOPT_TEST_COMPILE_OPTIONS})
suspopt_strict_warnings(suspopt_test_pch)
target_precompile_headers(suspopt_test_pch PRIVATE
  <algorithm> <cmath> <filesystem> <string> <vector>
  <gtest/gtest.h> <nlohmann/json.hpp> <Eigen/Core> <Eigen/Dense>
  "${PROJECT_SOURCE_DIR}/core/io/mechanism_file.h")

# One executable per unit under test: tests/<unit>_test.cc, linked with the libraries listed.
# RELEASE_ONLY: gtest patterns of tests the sanitizer tree leaves out. Only numerical studies at
# full size go there (a tolerance met, a minimum reached from every start): the sanitizers change
# nothing they check, they cost minutes under ASan, and the same code runs in the tree's other
# tests. END_TO_END: the test drives the suspopt command in child processes, built first. (Every
# translation unit of the sanitizer tree is instrumented alike: Eigen allocates differently
# under ASan, so mixing instrumented and plain code frees memory the other way.)
function(suspopt_add_test name)
  cmake_parse_arguments(ARG "END_TO_END" "" "RELEASE_ONLY" ${ARGN})
  add_executable(${name} ${name}.cc)
  target_link_libraries(${name} PRIVATE ${ARG_UNPARSED_ARGUMENTS} suspopt_test_support
                        GTest::gtest_main)
  suspopt_strict_warnings(${name})
  target_compile_options(${name} PRIVATE ${SUSPOPT_TEST_COMPILE_OPTIONS})
  target_precompile_headers(${name} REUSE_FROM suspopt_test_pch)
  set(filter "*")
  if(SUSPOPT_SANITIZE AND ARG_RELEASE_ONLY)
    list(JOIN ARG_RELEASE_ONLY ":" skipped)
    set(filter "*-${skipped}")
  endif()
  if(ARG_END_TO_END)
    add_dependencies(${name} suspopt_cli)
  endif()
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 TEST_FILTER "${filter}"
                       PROPERTIES TIMEOUT 300)
endfunction()

suspopt_add_test(carrier_frame_test suspopt_core)
suspopt_add_test(constraint_equations_test suspopt_core)
suspopt_add_test(frame_convention_test suspopt_core)
suspopt_add_test(kinematic_functions_test suspopt_core)
suspopt_add_test(mechanism_file_test suspopt_core)
suspopt_add_test(newton_sweep_test suspopt_core)
suspopt_add_test(rocker_test suspopt_core)
suspopt_add_test(mechanism_test suspopt_core)
suspopt_add_test(driver_test suspopt_core)
suspopt_add_test(link_kind_test suspopt_problems suspopt_solvers)
suspopt_add_test(mirror_test suspopt_core)
suspopt_add_test(axle_sweep_test suspopt_core)
suspopt_add_test(axle_mechanism_test suspopt_core)
suspopt_add_test(axle_roll_test suspopt_core)
suspopt_add_test(axle_sweep_table_test suspopt_core)
suspopt_add_test(t_bar_test suspopt_core)
suspopt_add_test(axle_design_test suspopt_usecases)
suspopt_add_test(axle_design_problem_test suspopt_usecases)
suspopt_add_test(central_difference_problem_test suspopt_problems suspopt_solvers)
suspopt_add_test(optimize_axle_test suspopt_usecases)
suspopt_add_test(suspension_explorer_test suspopt_usecases)
suspopt_add_test(travel_grid_test suspopt_core)
suspopt_add_test(cli_analyze_test suspopt_core END_TO_END)
suspopt_add_test(mechanism_scene_test suspopt_usecases)
suspopt_add_test(cli_report_test suspopt_core END_TO_END)
suspopt_add_test(cli_import_test suspopt_core END_TO_END)
# The front's search is the same code as pareto_search_test's and optimize_axle_test's (25.7 s
# under the sanitizers, 2.4 s without).
suspopt_add_test(cli_optimize_axle_test suspopt_core END_TO_END
                 RELEASE_ONLY *AParetoFrontWritesItsFiles)

# Tests written in Python run with Debian's python3 (its python3-jsonschema, python3-yaml,
# python3-numpy and python3-pytest, which scripts/setup installs), not whichever python3 comes
# first on the PATH.
find_program(SUSPOPT_SYSTEM_PYTHON python3 PATHS /usr/bin NO_DEFAULT_PATH REQUIRED)

# The installed package works from a prefix: install, then build examples/consumer against it
# (Release only: it checks the package, not the code, and its second build takes a minute under
# ASan).
if(NOT SUSPOPT_SANITIZE)
  set(python_dir "")
  if(SUSPOPT_PYTHON_BUILT)
    set(python_dir ${SUSPOPT_PYTHON_INSTALL_DIR})
  endif()
  add_test(NAME install_and_find_package
           COMMAND ${CMAKE_COMMAND} -DSOURCE=${PROJECT_SOURCE_DIR} -DBUILD=${PROJECT_BINARY_DIR}
                   -DWORK=${CMAKE_CURRENT_BINARY_DIR}/install_test -DPYTHON_DIR=${python_dir}
                   -DPYTHON=${SUSPOPT_SYSTEM_PYTHON} -P
                   ${CMAKE_CURRENT_SOURCE_DIR}/install_and_find_package.cmake)
  set_tests_properties(install_and_find_package PROPERTIES TIMEOUT 600)
endif()

add_test(NAME mechanism_schema
         COMMAND ${SUSPOPT_SYSTEM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/python/mechanism_schema_test.py)
# The Python module as a user meets it (pytest, Debian's python3-pytest), against the command
# line's output; where the module is built.
if(SUSPOPT_PYTHON_BUILT)
  add_test(NAME python_module
           COMMAND ${SUSPOPT_SYSTEM_PYTHON} -m pytest -q -p no:cacheprovider
                   ${CMAKE_CURRENT_SOURCE_DIR}/python/test_suspopt.py)
  set_tests_properties(python_module PROPERTIES
                       ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python;SUSPOPT_CLI=$<TARGET_FILE:suspopt_cli>"
                       TIMEOUT 300)
endif()
# The HTML report's pages in headless Chromium (Debian's chromium, which scripts/setup installs),
# driven by Playwright; where the page is built.
if(SUSPOPT_REPORT_PAGE_BUILT)
  find_program(SUSPOPT_CHROMIUM NAMES chromium chromium-browser)
  if(NOT SUSPOPT_CHROMIUM)
    message(WARNING "suspopt: no chromium: the report_pages test will fail (scripts/setup installs it)")
    set(SUSPOPT_CHROMIUM chromium)
  endif()
  add_test(NAME report_pages
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/browser/report_pages.sh $<TARGET_FILE:suspopt_cli>
                   ${PROJECT_SOURCE_DIR}/examples ${SUSPOPT_NODE} ${SUSPOPT_WEB_MODULES}
                   ${SUSPOPT_CHROMIUM})
  set_tests_properties(report_pages PROPERTIES TIMEOUT 300)
endif()
# Every command README.md and docs/ show, with its output where they show it. Release only: it
# checks the documents, not the code (which the sanitizer tree checks otherwise), and runs the
# commands at their real size.
if(NOT SUSPOPT_SANITIZE)
  add_test(NAME docs_commands
           COMMAND ${SUSPOPT_SYSTEM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/python/docs_commands_test.py)
  set_tests_properties(docs_commands PROPERTIES ENVIRONMENT "SUSPOPT_BUILD_DIR=${PROJECT_BINARY_DIR}"
                       TIMEOUT 1200)
endif()

# The sources' layout (docs/contributing.md): command and function lengths, internal headers.
add_test(NAME layout COMMAND ${SUSPOPT_SYSTEM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/python/layout_test.py)

suspopt_add_test(imposed_trajectory_test suspopt_core)
suspopt_add_test(joint_fit_problem_test suspopt_problems)
suspopt_add_test(linearized_least_squares_test suspopt_problems suspopt_solvers)
suspopt_add_test(ceres_solver_test suspopt_problems suspopt_solvers)
suspopt_add_test(ipopt_solver_test suspopt_problems suspopt_solvers)
suspopt_add_test(mechanism_synthesis_test suspopt_problems suspopt_solvers)
suspopt_add_test(cli_synthesize_test suspopt_core END_TO_END)
# Three optimisation outcomes at the paper's size (7 to 13 s under ASan; the other tests of the
# command run the same solves).
suspopt_add_test(cli_optimize_test suspopt_core END_TO_END
                 RELEASE_ONLY *PaperCaseBeatsThePerJointSynthesisInsideTheEnvelope
                              *MaxVariationIsAnEpsilonConstraint
                              *RandomStartsAreSeededAndJoinTheRuns)
suspopt_add_test(cli_identify_test suspopt_core END_TO_END)
suspopt_add_test(cli_pareto_test suspopt_problems END_TO_END)
suspopt_add_test(nist_problem_test suspopt_testsets)
suspopt_add_test(hs_problems_test suspopt_problems suspopt_solvers suspopt_testsets)
suspopt_add_test(nlopt_solver_test suspopt_problems suspopt_solvers)
suspopt_add_test(portfolio_solver_test suspopt_problems suspopt_solvers)
suspopt_add_test(harness_test suspopt_bench)
suspopt_add_test(suite_test suspopt_bench)
suspopt_add_test(bench_report_test suspopt_bench)
suspopt_add_test(study_test suspopt_bench)
suspopt_add_test(cli_bench_test suspopt_core END_TO_END)
suspopt_add_test(isolated_solver_test suspopt_problems suspopt_solvers)
suspopt_add_test(cli_robustness_test suspopt_core END_TO_END)
suspopt_add_test(cli_output_integrity_test suspopt_core END_TO_END)
suspopt_add_test(cli_study_robustness_test suspopt_core END_TO_END)
suspopt_add_test(cli_registry_test suspopt_cli_lib)
# Optimisations of every example corner: 4 s each in Release, 5 to 40 s under ASan; the sanitizer
# tree optimises the lightest, the trailing arm's (the same command and code as the others').
suspopt_add_test(cli_sign_convention_test suspopt_core END_TO_END
                 RELEASE_ONLY *GradientAskedFor/five_link* *GradientAskedFor/paper_3link*
                              *GradientAskedFor/double_wishbone* *GradientAskedFor/mcpherson*
                              *GradientAskedFor/sr_wishbone* *GradientAskedFor/parallelogram*)
suspopt_add_test(names_test suspopt_core)
suspopt_add_test(output_file_test suspopt_core)
suspopt_add_test(interrupt_cleanup_test suspopt_core)
suspopt_add_test(staged_directory_test suspopt_core)
suspopt_add_test(gnuplot_test suspopt_core)
suspopt_add_test(nist_dataset_test suspopt_testsets)
suspopt_add_test(child_process_test suspopt_problems suspopt_solvers)
suspopt_add_test(channel_test suspopt_core)
suspopt_add_test(ackermann_test suspopt_core)
suspopt_add_test(pose_sensitivity_test suspopt_core)
suspopt_add_test(criterion_test suspopt_core)
# Identification of every example: 3 s in Release, 21 s under ASan (the Huber test identifies
# one under the sanitizers too).
suspopt_add_test(whole_mechanism_problem_test suspopt_problems suspopt_solvers
                 RELEASE_ONLY *IdentifiesEveryExampleFromItsCurves)
# The staged solves (0.5 s in Release, 5.2 s under ASan) in the Release tree only: the Jacobian
# and start tests run the evaluation's code under the sanitizers.
suspopt_add_test(simultaneous_mechanism_problem_test suspopt_problems suspopt_solvers
                 RELEASE_ONLY *CeresInStagesReachesTheNestedOptimum *SparseAndDenseCeresAgree)
suspopt_add_test(design_objectives_test suspopt_problems)
suspopt_add_test(rms_bounded_problem_test suspopt_problems)
# The front's quality against the gradient solvers' single-criterion optima: 8 s in Release,
# 220 s under ASan; the same front on one and two threads, 12 s under ASan (the other tests evaluate
# on threads there too).
suspopt_add_test(pareto_search_test suspopt_problems suspopt_solvers
                 RELEASE_ONLY *FrontHoldsTheSingleCriterionOptima*
                              *AFixedSeedGivesTheSameFrontOnAnyNumberOfThreads)
suspopt_add_test(robust_loss_test suspopt_problems)
suspopt_add_test(csv_table_test suspopt_core)
suspopt_add_test(solver_test suspopt_problems suspopt_solvers)
suspopt_add_test(counting_problem_test suspopt_core)
suspopt_add_test(first_order_error_test suspopt_opt)
suspopt_add_test(parameter_covariance_test suspopt_opt)
suspopt_add_test(autodiff_problem_test suspopt_problems suspopt_solvers)
suspopt_add_test(analyze_test suspopt_usecases)
suspopt_add_test(optimize_test suspopt_usecases)
suspopt_add_test(identify_test suspopt_usecases)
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
# Every MGH minimum from its standard start: 4 s in Release, 70 s under ASan.
# The 20 000-unknown solves (Ceres and Ipopt) in the Release tree only: the n = 100 tests run the
# same sparse paths under the sanitizers. So is the minimal surface's solve (0.2 s in Release,
# 2.3 s under ASan): its derivatives test runs the sparse Hessian's code there.
suspopt_add_test(large_problems_test suspopt_problems suspopt_solvers suspopt_testsets
                 RELEASE_ONLY *AProblemTooLargeForDenseDerivativesIsSolvedSparsely
                              *IpoptSolvesTheMinimalSurfaceWithItsExactSparseHessian)
suspopt_add_test(mgh_problems_test suspopt_problems suspopt_solvers suspopt_testsets
                 RELEASE_ONLY *EveryMinimumIsReachedFromTheStandardStart)
if(SUSPOPT_WITH_MPI)
  suspopt_add_test(cli_bench_mpi_test suspopt_core END_TO_END)
  target_compile_definitions(cli_bench_mpi_test PRIVATE SUSPOPT_MPIEXEC="${SUSPOPT_MPIEXEC}")
endif()
