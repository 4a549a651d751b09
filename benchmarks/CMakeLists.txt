# The benchmark harness library (suites, isolated runs, reports) used by `suspopt bench`.
suspopt_library(suspopt_bench bench
  bench_case.cc
  bench_compare.cc
  bench_report.cc
  data_profile.cc
  harness.cc
  provenance.cc
  run_record.cc
  study.cc
  suite.cc)
target_link_libraries(suspopt_bench PUBLIC suspopt_problems suspopt_solvers suspopt_testsets)
# The commit the library was built from, refreshed at every build (provenance of a study).
set(SUSPOPT_STAMP_DIR ${CMAKE_CURRENT_BINARY_DIR}/generated)
add_custom_target(suspopt_build_stamp
  COMMAND ${CMAKE_COMMAND} -DSOURCE=${PROJECT_SOURCE_DIR}
          -DOUTPUT=${SUSPOPT_STAMP_DIR}/suspopt_build_stamp.h
          -P ${PROJECT_SOURCE_DIR}/cmake/WriteBuildStamp.cmake
  BYPRODUCTS ${SUSPOPT_STAMP_DIR}/suspopt_build_stamp.h
  COMMENT "Recording the git commit")
add_dependencies(suspopt_bench suspopt_build_stamp)
target_include_directories(suspopt_bench PRIVATE ${SUSPOPT_STAMP_DIR})
target_compile_definitions(suspopt_bench PRIVATE SUSPOPT_VERSION="${PROJECT_VERSION}"
                           SUSPOPT_BUILD_TYPE="${CMAKE_BUILD_TYPE}")

if(SUSPOPT_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_executable(sweep_benchmark sweep_benchmark.cc)
  target_link_libraries(sweep_benchmark PRIVATE suspopt_core suspopt_usecases benchmark::benchmark)
  target_compile_definitions(sweep_benchmark PRIVATE SUSPOPT_EXAMPLES_DIR="${PROJECT_SOURCE_DIR}/examples")
  suspopt_strict_warnings(sweep_benchmark)

  add_executable(axle_design_benchmark axle_design_benchmark.cc)
  target_link_libraries(axle_design_benchmark PRIVATE suspopt_usecases benchmark::benchmark)
  target_compile_definitions(axle_design_benchmark PRIVATE SUSPOPT_EXAMPLES_DIR="${PROJECT_SOURCE_DIR}/examples")
  suspopt_strict_warnings(axle_design_benchmark)
  add_executable(axle_benchmark axle_benchmark.cc)
  target_link_libraries(axle_benchmark PRIVATE suspopt_core benchmark::benchmark)
  target_compile_definitions(axle_benchmark PRIVATE SUSPOPT_EXAMPLES_DIR="${PROJECT_SOURCE_DIR}/examples")
  suspopt_strict_warnings(axle_benchmark)

  add_executable(large_problem_benchmark large_problem_benchmark.cc)
  target_link_libraries(large_problem_benchmark PRIVATE suspopt_testsets suspopt_solvers benchmark::benchmark)
  suspopt_strict_warnings(large_problem_benchmark)

  add_executable(synthesis_benchmark synthesis_benchmark.cc)
  target_link_libraries(synthesis_benchmark PRIVATE suspopt_problems suspopt_solvers benchmark::benchmark)
  target_compile_definitions(synthesis_benchmark PRIVATE SUSPOPT_EXAMPLES_DIR="${PROJECT_SOURCE_DIR}/examples")
  suspopt_strict_warnings(synthesis_benchmark)

  add_executable(whole_mechanism_benchmark whole_mechanism_benchmark.cc)
  target_link_libraries(whole_mechanism_benchmark PRIVATE suspopt_problems suspopt_solvers benchmark::benchmark)
  target_compile_definitions(whole_mechanism_benchmark PRIVATE SUSPOPT_EXAMPLES_DIR="${PROJECT_SOURCE_DIR}/examples")
  suspopt_strict_warnings(whole_mechanism_benchmark)

  add_executable(pareto_benchmark pareto_benchmark.cc)
  target_link_libraries(pareto_benchmark PRIVATE suspopt_problems suspopt_solvers benchmark::benchmark)
  target_compile_definitions(pareto_benchmark PRIVATE SUSPOPT_EXAMPLES_DIR="${PROJECT_SOURCE_DIR}/examples")
  suspopt_strict_warnings(pareto_benchmark)

  # The bare program calls Ipopt's C interface itself (the solvers' import is theirs).
  find_package(PkgConfig REQUIRED)
  pkg_check_modules(IPOPT_C REQUIRED IMPORTED_TARGET ipopt)
  add_executable(ipopt_hs71_benchmark ipopt_hs71_benchmark.cc)
  target_link_libraries(ipopt_hs71_benchmark PRIVATE suspopt_bench PkgConfig::IPOPT_C
                        benchmark::benchmark)
  suspopt_strict_warnings(ipopt_hs71_benchmark)

  add_executable(autodiff_benchmark autodiff_benchmark.cc)
  target_link_libraries(autodiff_benchmark PRIVATE suspopt_opt Ceres::ceres benchmark::benchmark)
  suspopt_strict_warnings(autodiff_benchmark)

  add_executable(mechanism_reader_benchmark mechanism_reader_benchmark.cc)
  target_link_libraries(mechanism_reader_benchmark PRIVATE suspopt_core benchmark::benchmark)
  target_compile_definitions(mechanism_reader_benchmark PRIVATE SUSPOPT_EXAMPLES_DIR="${PROJECT_SOURCE_DIR}/examples")
  suspopt_strict_warnings(mechanism_reader_benchmark)
endif()
