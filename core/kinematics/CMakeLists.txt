# The kinematic model and analysis: Eigen only (channel.h uses Ceres' header-only Jet as its
# forward-mode number; nothing links Ceres).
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
  description_checks.cc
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
  travel_grid.cc)
target_link_libraries(suspopt_kinematics PUBLIC suspopt_common Eigen3::Eigen)
