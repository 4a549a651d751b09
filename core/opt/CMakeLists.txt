suspopt_library(suspopt_opt opt
  counting_problem.cc
  first_order_error.cc
  parameter_covariance.cc
  problem.cc
  sparsity_pattern.cc
  solver.cc)
target_link_libraries(suspopt_opt PUBLIC suspopt_common suspopt_ceres_headers Eigen3::Eigen
                                         nlohmann_json::nlohmann_json)
