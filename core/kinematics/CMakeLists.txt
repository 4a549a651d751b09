# The kinematic model and analysis: Eigen, and Ceres' header-only Jet as its forward-mode number
# (channel.h; nothing links Ceres).
# The sources in the order of their file names, internal/ ones among them: the unity build batches
# them in this order, and the sweep's speed depends on which files share a batch (measured: 6 %
# slower with description_checks.cc last).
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
  channel_derivatives.cc
  constraint_equations.cc
  criterion.cc
  internal/description_checks.cc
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
  wheel_state.cc)
target_link_libraries(suspopt_kinematics PUBLIC suspopt_common suspopt_ceres_headers Eigen3::Eigen)
