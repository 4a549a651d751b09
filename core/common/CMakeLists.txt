suspopt_library(suspopt_common common
  internal/dense_decompositions.cc
  interrupt.cc
  names.cc
  internal/utf8.cc)
target_include_directories(suspopt_common PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/suspopt>)
target_link_libraries(suspopt_common PUBLIC Eigen3::Eigen)
