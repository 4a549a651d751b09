# libFuzzer targets (clang only): scripts/setup --fuzz builds them, scripts/test --fuzz SECONDS
# runs each, seeded from the examples, the NIST data, the identification curves and
# tests/fuzz/seeds. Each links only what it reads with: the mechanism and CSV readers are in
# suspopt_core; the NIST reader's two files, the study reader's two, the result-record reader and
# the axle targets' reader (problems/axle_design_problem.cc) are compiled in (the rest
# of suspopt_problems and suspopt_bench, the test problems' automatic differentiation above all,
# would take minutes to build with the fuzzer's instrumentation and is never reached).
add_executable(mechanism_reader_fuzz mechanism_reader_fuzz.cc)
target_link_libraries(mechanism_reader_fuzz PRIVATE suspopt_core)
add_executable(nist_reader_fuzz nist_reader_fuzz.cc ${PROJECT_SOURCE_DIR}/problems/testsets/nist_dataset.cc
                                ${PROJECT_SOURCE_DIR}/problems/testsets/nist_problem.cc)
target_link_libraries(nist_reader_fuzz PRIVATE suspopt_core)
add_executable(targets_csv_fuzz targets_csv_fuzz.cc
                                ${PROJECT_SOURCE_DIR}/problems/axle_design_problem.cc)
target_link_libraries(targets_csv_fuzz PRIVATE suspopt_core)
add_executable(study_reader_fuzz study_reader_fuzz.cc ${PROJECT_SOURCE_DIR}/benchmarks/study.cc
                                 ${PROJECT_SOURCE_DIR}/benchmarks/run_record.cc)
target_link_libraries(study_reader_fuzz PRIVATE suspopt_core)
add_executable(result_record_fuzz result_record_fuzz.cc
               ${PROJECT_SOURCE_DIR}/usecases/result_record.cc
               ${PROJECT_SOURCE_DIR}/usecases/html_report.cc
               ${PROJECT_SOURCE_DIR}/usecases/analyze.cc
               ${PROJECT_SOURCE_DIR}/usecases/mechanism_scene.cc)
target_link_libraries(result_record_fuzz PRIVATE suspopt_core)
foreach(name mechanism_reader_fuzz nist_reader_fuzz targets_csv_fuzz study_reader_fuzz
             result_record_fuzz)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  suspopt_strict_warnings(${name})
endforeach()
