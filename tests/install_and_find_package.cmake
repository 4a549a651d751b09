# Installs the build tree into a scratch prefix, builds examples/library against it with
# find_package(suspopt) and runs its programs.
file(REMOVE_RECURSE ${WORK})
execute_process(COMMAND ${CMAKE_COMMAND} --install ${BUILD} --prefix ${WORK}/prefix
                RESULT_VARIABLE rc OUTPUT_QUIET)
if(rc)
  message(FATAL_ERROR "install failed: ${rc}")
endif()
# Each component alone: a consumer of every one of its installed headers, found with that
# component only; below solvers, NLopt and pagmo are hidden from find_package, so that a component
# that looked for them would fail to configure (Ceres is found for its header-only Jet).
set(folders common=core/common opt=core/opt kinematics=core/kinematics io=core/io
            problems=problems testsets=problems/testsets solvers=solvers usecases=usecases
            bench=benchmarks)
foreach(pair IN LISTS folders)
  string(REPLACE "=" ";" pair "${pair}")
  list(GET pair 0 component)
  list(GET pair 1 folder)
  set(args -DCMAKE_PREFIX_PATH=${WORK}/prefix -DCMAKE_BUILD_TYPE=Release -DCOMPONENT=${component}
           -DHEADERS_DIR=${WORK}/prefix/include/suspopt/${folder})
  if(component MATCHES "^(common|opt|kinematics|io|problems|testsets)$")
    list(APPEND args -DCMAKE_DISABLE_FIND_PACKAGE_NLopt=ON -DCMAKE_DISABLE_FIND_PACKAGE_pagmo=ON)
  endif()
  execute_process(COMMAND ${CMAKE_COMMAND} -S ${SOURCE}/tests/install_test
                          -B ${WORK}/component-${component} ${args}
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc)
    execute_process(COMMAND ${CMAKE_COMMAND} --build ${WORK}/component-${component}
                    RESULT_VARIABLE rc OUTPUT_VARIABLE build_out ERROR_VARIABLE err)
  endif()
  if(rc)
    message(FATAL_ERROR "a consumer of suspopt::${component} alone failed:\n${out}\n${err}")
  endif()
  string(REGEX MATCH "suspopt::${component}: [0-9]+ headers" headers "${out}")
  message(STATUS "${headers} compiled alone")
endforeach()
foreach(internal core/common/internal core/io/internal core/kinematics/internal solvers/internal)
  if(EXISTS ${WORK}/prefix/include/suspopt/${internal})
    message(FATAL_ERROR "the install holds the internal headers of ${internal}")
  endif()
endforeach()

# The library examples, twice: the sweep alone from the kinematics and io components with
# NLopt and pagmo hidden from find_package, then all of them.
foreach(variant kinematics all)
  set(args -DCMAKE_PREFIX_PATH=${WORK}/prefix -DCMAKE_BUILD_TYPE=Release)
  if(variant STREQUAL "kinematics")
    list(APPEND args -DKINEMATICS_ONLY=ON -DCMAKE_DISABLE_FIND_PACKAGE_NLopt=ON
         -DCMAKE_DISABLE_FIND_PACKAGE_pagmo=ON)
  endif()
  execute_process(COMMAND ${CMAKE_COMMAND} -S ${SOURCE}/examples/library -B ${WORK}/${variant}
                          ${args}
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(rc)
    message(FATAL_ERROR "configuring the library examples (${variant}) failed:\n${out}\n${err}")
  endif()
  execute_process(COMMAND ${CMAKE_COMMAND} --build ${WORK}/${variant}
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(rc)
    message(FATAL_ERROR "building the library examples (${variant}) failed:\n${out}\n${err}")
  endif()
  execute_process(COMMAND ${WORK}/${variant}/sweep
                          ${WORK}/prefix/share/suspopt/examples/paper_3link_rear.yaml
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(rc OR NOT out MATCHES "paper-3link-rear: 161 positions, max \\|d_track\\| 33[.]29.* max \\|d_camber\\| 4[.]775[0-9]* deg")
    message(FATAL_ERROR "the sweep failed (${rc}):\n${out}\n${err}")
  endif()
  message(STATUS "${variant}: ${out}")
endforeach()
set(examples ${WORK}/all)

# A problem of the user's own, by AutoDiff, solved by every solver that takes it and run as a
# suite: the gradient-based solvers converge to b = 0.5016, the suite's reports are written.
execute_process(COMMAND ${examples}/user_problem ${WORK}/decay
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
string(REGEX MATCHALL "on decay: converged" converged "${out}")
list(LENGTH converged converged_count)
if(rc OR converged_count LESS 4 OR NOT out MATCHES "decay +ceres +2 +2 +0 +0 +max [|]b - b[*][|] [0-9.]+e-0[6-9]"
   OR NOT EXISTS ${WORK}/decay/results.json)
  message(FATAL_ERROR "the user problem failed (${rc}):\n${out}\n${err}")
endif()
message(STATUS "user problem: ${converged_count} solvers converged")

# A fit whose data size is read at run time (kDynamic residuals), by Ceres and Ipopt through the
# registry: both converge to a = 2, b = 0.5 within the noise.
execute_process(COMMAND ${examples}/autodiff_fit 50
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(rc OR NOT out MATCHES "ceres on decay: converged[^\n]*a = 2[.]00[0-9]*, b = 0[.]50"
   OR NOT out MATCHES "ipopt on decay: converged[^\n]*a = 2[.]00[0-9]*, b = 0[.]50")
  message(FATAL_ERROR "the run-time sized fit failed (${rc}):\n${out}\n${err}")
endif()
message(STATUS "autodiff fit: ceres and ipopt converged")

# The whole-mechanism optimisation through Optimize.
execute_process(COMMAND ${examples}/optimize
                        ${WORK}/prefix/share/suspopt/examples/double_wishbone_front.yaml
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(rc OR NOT out MATCHES "double-wishbone-front optimized with ceres \\(from the design start\\): converged")
  message(FATAL_ERROR "the optimisation failed (${rc}):\n${out}\n${err}")
endif()
message(STATUS "optimize: converged")

# A consumer that prints, then solves with Ipopt isolated (each fit in a forked child), through
# a pipe: every line once (the library flushes before it forks; its children print nothing).
execute_process(COMMAND ${examples}/synthesis_summary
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
             share/suspopt/examples/library/CMakeLists.txt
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

# The Python package from the moved prefix, where the module is built: the paper's case swept.
if(PYTHON_DIR)
  execute_process(
    COMMAND ${CMAKE_COMMAND} -E env PYTHONPATH=${WORK}/moved-prefix/${PYTHON_DIR} ${PYTHON} -c
            "import suspopt; m = suspopt.load('${WORK}/moved-prefix/share/suspopt/examples/paper_3link_rear.yaml'); c = m.analyze(as_frame=False); print(m.name, len(c['travel_mm']), round(max(abs(c['d_track_mm'])), 2))"
    RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(rc OR NOT out MATCHES "paper-3link-rear 161 33[.]29")
    message(FATAL_ERROR "the installed Python package failed (${rc}):\n${out}\n${err}")
  endif()
  message(STATUS "installed Python package: ${out}")
endif()
