# Programs that link the installed suspopt library (docs/library.md):
#   cmake -S examples/library -B build-library -DCMAKE_PREFIX_PATH=<install prefix>
# With -DKINEMATICS_ONLY=ON only the sweep is built, from the kinematics and io components:
# Ceres, Ipopt, NLopt and pagmo are not looked for.
cmake_minimum_required(VERSION 3.25)
project(suspopt_library_examples LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
option(KINEMATICS_ONLY "Build the sweep alone, from the kinematics and io components" OFF)

if(KINEMATICS_ONLY)
  find_package(suspopt 0.1 REQUIRED COMPONENTS kinematics io)
else()
  find_package(suspopt 0.1 REQUIRED)
endif()
add_executable(sweep sweep.cc)
target_link_libraries(sweep PRIVATE suspopt::kinematics suspopt::io)
if(KINEMATICS_ONLY)
  return()
endif()

add_executable(autodiff_fit autodiff_fit.cc)
target_link_libraries(autodiff_fit PRIVATE suspopt::solvers)
add_executable(user_problem user_problem.cc)
target_link_libraries(user_problem PRIVATE suspopt::solvers suspopt::bench)
add_executable(optimize optimize.cc)
target_link_libraries(optimize PRIVATE suspopt::usecases)
add_executable(synthesis_summary synthesis_summary.cc)
target_link_libraries(synthesis_summary PRIVATE suspopt::suspopt)
