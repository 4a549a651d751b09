# Installs the build tree into a scratch prefix, builds examples/consumer against it with
# find_package(suspopt) and runs it on the paper's case.
file(REMOVE_RECURSE ${WORK})
execute_process(COMMAND ${CMAKE_COMMAND} --install ${BUILD} --prefix ${WORK}/prefix
                RESULT_VARIABLE rc OUTPUT_QUIET)
if(rc)
  message(FATAL_ERROR "install failed: ${rc}")
endif()
set(flags "")
if(SANITIZE)
  set(flags "-fsanitize=address,undefined")  # the library was built with them
endif()
execute_process(COMMAND ${CMAKE_COMMAND} -S ${SOURCE}/examples/consumer -B ${WORK}/consumer
                        -DCMAKE_PREFIX_PATH=${WORK}/prefix -DCMAKE_BUILD_TYPE=Release
                        -DCMAKE_CXX_FLAGS=${flags}
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(rc)
  message(FATAL_ERROR "configuring the consumer failed:\n${out}\n${err}")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} --build ${WORK}/consumer
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(rc)
  message(FATAL_ERROR "building the consumer failed:\n${out}\n${err}")
endif()
execute_process(COMMAND ${WORK}/consumer/sweep_summary
                        ${WORK}/prefix/share/suspopt/examples/paper_3link_rear.yaml
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(rc OR NOT out MATCHES "paper-3link-rear: 161 positions")
  message(FATAL_ERROR "the consumer failed (${rc}):\n${out}\n${err}")
endif()
message(STATUS "${out}")

# A consumer that prints, then solves with the default Ipopt (each fit in a forked child), through
# a pipe: every line once (the library flushes before it forks; its children print nothing).
execute_process(COMMAND ${WORK}/consumer/synthesis_summary
                        ${WORK}/prefix/share/suspopt/examples/paper_3link_rear.yaml
                COMMAND cat
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
string(REGEX MATCHALL "synthesis with ipopt" headers "${out}")
string(REGEX MATCHALL "printed with printf" printed "${out}")
list(LENGTH headers header_count)
list(LENGTH printed printf_count)
if(rc OR NOT header_count EQUAL 1 OR NOT printf_count EQUAL 1 OR NOT out MATCHES "converged")
  message(FATAL_ERROR "the piped consumer printed its lines ${header_count} and ${printf_count} "
                      "times (${rc}):\n${out}\n${err}")
endif()
message(STATUS "piped consumer: each line once")

# The installed tree: the command, every example (curves, the consumer, the study baseline), the
# reference data and the documentation.
foreach(path bin/suspopt share/suspopt/examples/paper_3link_rear.yaml
             share/suspopt/examples/identification/double_wishbone_front_noisy.csv
             share/suspopt/examples/consumer/CMakeLists.txt
             share/suspopt/examples/optimize/mcpherson_steering_targets.yaml
             share/suspopt/data/nist/Misra1a.dat share/suspopt/baseline/nist-hs/results.json
             share/suspopt/docs/mechanism-file.md share/suspopt/docs/mechanism.schema.json)
  if(NOT EXISTS ${WORK}/prefix/${path})
    message(FATAL_ERROR "the install lacks ${path}")
  endif()
endforeach()
execute_process(COMMAND ${WORK}/prefix/bin/suspopt --version
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(rc OR NOT out MATCHES "^suspopt [0-9]+\\.[0-9]+\\.[0-9]+ \\(commit [0-9a-f]+")
  message(FATAL_ERROR "suspopt --version printed (${rc}):\n${out}\n${err}")
endif()
message(STATUS "${out}")

# The installed command finds its reference data in the prefix, not in the source tree: the
# prefix is moved elsewhere first (so no path recorded at build time can point at it), and the
# study runs from a scratch directory.
file(RENAME ${WORK}/prefix ${WORK}/moved-prefix)
file(MAKE_DIRECTORY ${WORK}/elsewhere)
execute_process(COMMAND ${WORK}/moved-prefix/bin/suspopt bench --suite hs --solvers nlopt-slsqp
                        --quiet --out study
                WORKING_DIRECTORY ${WORK}/elsewhere
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(rc OR NOT out MATCHES "hs +nlopt-slsqp +42 +38 ")
  message(FATAL_ERROR "the installed bench failed (${rc}):\n${out}\n${err}")
endif()
file(READ ${WORK}/elsewhere/study/results.json results)
string(JSON data_dir GET "${results}" provenance data_dir)
if(NOT data_dir STREQUAL "${WORK}/moved-prefix/share/suspopt/data")
  message(FATAL_ERROR "the installed bench read its data from ${data_dir}")
endif()
message(STATUS "installed bench: 38 of 42 HS problems solved with data from ${data_dir}")
