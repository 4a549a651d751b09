cmake_minimum_required(VERSION 3.25)
project(suspopt VERSION 0.1.0 DESCRIPTION "Kinematic synthesis of wheel suspensions" LANGUAGES CXX)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(SUSPOPT_BUILD_TESTS "Build the GoogleTest suites" ON)
option(SUSPOPT_BUILD_BENCHMARKS "Build the Google Benchmark micro-benchmarks" ON)
option(SUSPOPT_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(SUSPOPT_FUZZ "Build the libFuzzer targets of tests/fuzz (clang; with ASan and UBSan)" OFF)
# The sanitizer and fuzz trees build no Python module: Python cannot load an instrumented one
# without preloading the sanitizer runtime.
option(SUSPOPT_BUILD_PYTHON "Build the Python module where python3-dev and pybind11-dev are" ON)
option(SUSPOPT_BUILD_REPORT_PAGE "Build the HTML report's page where Node.js and npm are" ON)
# The libraries compile their sources in batches of up to 8 (CMake's unity build): the headers'
# templates (Eigen, Ceres' Jets, nlohmann-json) are then instantiated once per batch, not once per
# file. Measured in docs/performance.md "Continuous integration". OFF builds file by file, as
# the fuzz tree does, which keeps the sources correct either way.
option(SUSPOPT_UNITY_BUILD "Compile each library's sources in batches (faster cold builds)" ON)

include(GNUInstallDirs)
include(cmake/SuspoptTargets.cmake)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(Ceres 2.0 REQUIRED)
# libcsv (Debian libcsv-dev) has no CMake or pkg-config file.
find_path(SUSPOPT_CSV_INCLUDE_DIR csv.h REQUIRED)
find_library(SUSPOPT_CSV_LIBRARY csv REQUIRED)

# The sanitizer and fuzz trees keep line tables only (-g1 after the configuration's -g): the
# reports' stack traces still name file and line, and the build takes about a quarter less
# (measured on hs_problems.cc under ASan: 119 s instead of 161 s).
if(SUSPOPT_SANITIZE)
  # -O1 (ASan's recommended level) after the build type's -O2: measured a third less compile time
  # per translation unit here, which the sanitizer phase of CI is mostly made of. UBSan without
  # its null and alignment checks, which instrument every pointer dereference: together they
  # doubled the compile time (core/kinematics/channel.cc: 23 s, 12.7 s without them), a null
  # dereference is still ASan's SEGV report with its stack, and misalignment is benign on x86-64
  # in code that does no type punning. Every other UBSan check stays.
  add_compile_options(-fsanitize=address,undefined -fno-sanitize=alignment,null
                      -fno-omit-frame-pointer -fno-sanitize-recover=undefined -g1 -O1)
  add_link_options(-fsanitize=address,undefined)
endif()

if(SUSPOPT_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "SUSPOPT_FUZZ needs clang (libFuzzer): -DCMAKE_CXX_COMPILER=clang++")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer
                      -fno-sanitize-recover=undefined -g1)
  add_link_options(-fsanitize=address,undefined)
endif()

add_subdirectory(core)
add_subdirectory(problems)
add_subdirectory(solvers)
add_subdirectory(usecases)
add_subdirectory(benchmarks)
add_subdirectory(apps)
set(SUSPOPT_PYTHON_BUILT OFF)
if(SUSPOPT_BUILD_PYTHON AND NOT SUSPOPT_SANITIZE AND NOT SUSPOPT_FUZZ)
  add_subdirectory(python)
endif()

set(SUSPOPT_REPORT_PAGE_BUILT OFF)
if(SUSPOPT_BUILD_REPORT_PAGE AND NOT SUSPOPT_SANITIZE AND NOT SUSPOPT_FUZZ)
  add_subdirectory(web)
endif()

if(SUSPOPT_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(SUSPOPT_FUZZ)
  add_subdirectory(tests/fuzz)
endif()

# Umbrella target: what programs linking the library use.
add_library(suspopt INTERFACE)
add_library(suspopt::suspopt ALIAS suspopt)
target_link_libraries(suspopt INTERFACE suspopt_core suspopt_problems suspopt_solvers suspopt_usecases)

include(CMakePackageConfigHelpers)
install(TARGETS suspopt suspopt_core suspopt_ceres_headers suspopt_common suspopt_opt
                suspopt_kinematics suspopt_io
                suspopt_problems suspopt_testsets suspopt_solvers suspopt_usecases suspopt_bench EXPORT suspoptTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} ${CMAKE_INSTALL_INCLUDEDIR}/suspopt)
install(EXPORT suspoptTargets NAMESPACE suspopt:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/suspopt)
configure_package_config_file(cmake/suspoptConfig.cmake.in
                              ${CMAKE_CURRENT_BINARY_DIR}/suspoptConfig.cmake
                              INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/suspopt)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/suspoptConfigVersion.cmake
                                 COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/suspoptConfig.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/suspoptConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/suspopt)
# Everything a user of the install reads: every example (mechanisms, curves, the library
# programs, the figures), the reference data, the baseline study and the documentation.
install(DIRECTORY examples/ DESTINATION ${CMAKE_INSTALL_DATADIR}/suspopt/examples)
install(DIRECTORY problems/data/ DESTINATION ${CMAKE_INSTALL_DATADIR}/suspopt/data)
install(DIRECTORY benchmarks/baseline/ DESTINATION ${CMAKE_INSTALL_DATADIR}/suspopt/baseline)
install(DIRECTORY docs/ DESTINATION ${CMAKE_INSTALL_DATADIR}/suspopt/docs)
