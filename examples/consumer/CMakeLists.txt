# A program that links the installed suspopt library:
#   cmake -S examples/consumer -B build-consumer -DCMAKE_PREFIX_PATH=<install prefix>
cmake_minimum_required(VERSION 3.25)
project(suspopt_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
find_package(suspopt 0.1 REQUIRED)
add_executable(sweep_summary sweep_summary.cc)
target_link_libraries(sweep_summary PRIVATE suspopt::suspopt)
add_executable(synthesis_summary synthesis_summary.cc)
target_link_libraries(synthesis_summary PRIVATE suspopt::suspopt)
