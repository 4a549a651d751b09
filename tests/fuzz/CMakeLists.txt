# libFuzzer targets (clang only): scripts/setup --fuzz builds them, scripts/test --fuzz SECONDS
# runs each, seeded from the examples and the NIST data. Each links only what it reads with: the
# mechanism reader is in suspopt_core; the NIST reader's two files are compiled in (the rest of
# suspopt_problems, the test problems' automatic differentiation above all, would take minutes
# to build with the fuzzer's instrumentation and is never reached).
add_executable(mechanism_reader_fuzz mechanism_reader_fuzz.cc)
target_link_libraries(mechanism_reader_fuzz PRIVATE suspopt_core)
add_executable(nist_reader_fuzz nist_reader_fuzz.cc ${PROJECT_SOURCE_DIR}/problems/nist_dataset.cc
                                ${PROJECT_SOURCE_DIR}/problems/nist_problem.cc)
target_link_libraries(nist_reader_fuzz PRIVATE suspopt_core)
foreach(name mechanism_reader_fuzz nist_reader_fuzz)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  suspopt_strict_warnings(${name})
endforeach()
