find_package(PkgConfig REQUIRED)
pkg_check_modules(IPOPT REQUIRED IMPORTED_TARGET ipopt)
find_package(pagmo REQUIRED)
find_package(NLopt CONFIG REQUIRED HINTS /usr/lib/${CMAKE_LIBRARY_ARCHITECTURE}/cmake/nlopt_cxx)

suspopt_library(suspopt_solvers solvers
  ceres_solver.cc
  internal/child_process.cc
  ipopt_solver.cc
  internal/isolated_solver.cc
  library_versions.cc
  linearized_least_squares.cc
  nlopt_solver.cc
  pareto_search.cc
  portfolio_solver.cc
  solver_registry.cc)
target_link_libraries(suspopt_solvers PUBLIC suspopt_opt suspopt_io PRIVATE Ceres::ceres PkgConfig::IPOPT NLopt::nlopt_cxx Pagmo::pagmo)
