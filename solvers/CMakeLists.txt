find_package(PkgConfig REQUIRED)
pkg_check_modules(IPOPT REQUIRED IMPORTED_TARGET ipopt)
find_package(NLopt CONFIG REQUIRED HINTS /usr/lib/${CMAKE_LIBRARY_ARCHITECTURE}/cmake/nlopt_cxx)

add_library(suspopt_solvers STATIC
  ceres_solver.cc
  ipopt_solver.cc
  linearized_least_squares.cc
  nlopt_solver.cc
  portfolio_solver.cc
  solver_factory.cc)
add_library(suspopt::solvers ALIAS suspopt_solvers)
set_target_properties(suspopt_solvers PROPERTIES EXPORT_NAME solvers POSITION_INDEPENDENT_CODE ON)
target_link_libraries(suspopt_solvers PUBLIC suspopt_problems PRIVATE Ceres::ceres PkgConfig::IPOPT NLopt::nlopt_cxx)
suspopt_strict_warnings(suspopt_solvers)
install(FILES ceres_solver.h ipopt_solver.h linearized_least_squares.h nlopt_solver.h portfolio_solver.h solver_factory.h
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/suspopt/solvers)
