suspopt_library(suspopt_common common
  interrupt.cc
  names.cc
  internal/dense_decompositions.cc
  internal/utf8.cc)
target_include_directories(suspopt_common PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/suspopt>)
target_link_libraries(suspopt_common PUBLIC Eigen3::Eigen)
