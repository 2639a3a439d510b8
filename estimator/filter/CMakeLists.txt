# The robot-centric EKF: state layout, IMU propagation, feature update, feature management.
add_library(dve_filter
  filter_config.cc
  bearing.cc
  propagation.cc
  update.cc
  consensus.cc
  robocentric_ekf.cc)
target_link_libraries(dve_filter PUBLIC dve_core)
