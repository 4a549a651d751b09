# libFuzzer targets (clang only): scripts/setup --fuzz builds them, scripts/test --fuzz SECONDS
# runs each, seeded from the examples and the NIST data.
foreach(name mechanism_reader_fuzz nist_reader_fuzz)
  add_executable(${name} ${name}.cc)
  target_link_libraries(${name} PRIVATE suspopt_problems)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  suspopt_strict_warnings(${name})
endforeach()
