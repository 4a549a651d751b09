# The kinematic model and analysis: Eigen, and Ceres' header-only Jet as its forward-mode number
# (channel.h; nothing links Ceres).
suspopt_library(suspopt_kinematics kinematics
  ackermann.cc
  axle_design.cc
  axle_mechanism.cc
  axle_quantities.cc
  axle_roll.cc
  axle_sweep.cc
  body_motion.cc
  carrier_frame.cc
  channel.cc
  constraint_equations.cc
  criterion.cc
  frame_convention.cc
  imposed_trajectory.cc
  kinematic_functions.cc
  link_kind.cc
  mechanism.cc
  mirror.cc
  newton_sweep.cc
  pose_sensitivity.cc
  position_constraint.cc
  t_bar.cc
  travel_grid.cc
  internal/description_checks.cc)
target_link_libraries(suspopt_kinematics PUBLIC suspopt_common suspopt_ceres_headers Eigen3::Eigen)
