# A consumer of one suspopt component alone (tests/install_and_find_package.cmake): a translation
# unit that includes every installed header of the component's folder, linked with the
# component's target and found by find_package(suspopt COMPONENTS <component>), so that each
# component's headers compile with what its package config looks for, and no public header
# reaches for one that is not installed.
#   cmake -S tests/install_test -B DIR -DCOMPONENT=io -DHEADERS_DIR=<prefix>/include/suspopt/core/io
cmake_minimum_required(VERSION 3.25)
project(suspopt_component_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
find_package(suspopt 0.1 REQUIRED COMPONENTS ${COMPONENT})
file(GLOB headers RELATIVE ${HEADERS_DIR} ${HEADERS_DIR}/*.h)
if(NOT headers)
  message(FATAL_ERROR "no header of ${COMPONENT} in ${HEADERS_DIR}")
endif()
set(text "// Every header of suspopt::${COMPONENT}.\n")
foreach(header IN LISTS headers)
  string(APPEND text "#include \"${HEADERS_DIR}/${header}\"\n")
endforeach()
string(APPEND text "int main() { return 0; }\n")
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/every_header.cc "${text}")
add_executable(consumer ${CMAKE_CURRENT_BINARY_DIR}/every_header.cc)
target_link_libraries(consumer PRIVATE suspopt::${COMPONENT})
list(LENGTH headers count)
message(STATUS "suspopt::${COMPONENT}: ${count} headers")
