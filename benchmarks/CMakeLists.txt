# The benchmark harness library (suites, isolated runs, reports) used by `suspopt bench`.
suspopt_library(suspopt_bench bench
  bench_case.cc
  bench_report.cc
  harness.cc)
target_link_libraries(suspopt_bench PUBLIC suspopt_solvers)

if(SUSPOPT_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_executable(sweep_benchmark sweep_benchmark.cc)
  target_link_libraries(sweep_benchmark PRIVATE suspopt_core benchmark::benchmark)
  target_compile_definitions(sweep_benchmark PRIVATE SUSPOPT_EXAMPLES_DIR="${PROJECT_SOURCE_DIR}/examples")
  suspopt_strict_warnings(sweep_benchmark)

  add_executable(synthesis_benchmark synthesis_benchmark.cc)
  target_link_libraries(synthesis_benchmark PRIVATE suspopt_solvers benchmark::benchmark)
  target_compile_definitions(synthesis_benchmark PRIVATE SUSPOPT_EXAMPLES_DIR="${PROJECT_SOURCE_DIR}/examples")
  suspopt_strict_warnings(synthesis_benchmark)

  add_executable(whole_mechanism_benchmark whole_mechanism_benchmark.cc)
  target_link_libraries(whole_mechanism_benchmark PRIVATE suspopt_solvers benchmark::benchmark)
  target_compile_definitions(whole_mechanism_benchmark PRIVATE SUSPOPT_EXAMPLES_DIR="${PROJECT_SOURCE_DIR}/examples")
  suspopt_strict_warnings(whole_mechanism_benchmark)

  add_executable(mechanism_reader_benchmark mechanism_reader_benchmark.cc)
  target_link_libraries(mechanism_reader_benchmark PRIVATE suspopt_core benchmark::benchmark)
  target_compile_definitions(mechanism_reader_benchmark PRIVATE SUSPOPT_EXAMPLES_DIR="${PROJECT_SOURCE_DIR}/examples")
  suspopt_strict_warnings(mechanism_reader_benchmark)
endif()
