# Sensor models: low-light colour camera (EMVA 1288), D435 depth, strapdown IMU (Kalibr), and
# the Allan deviation used to check the IMU. Each model is a pure function of (truth, config,
# its named random stream).
add_library(dve_sensors
  allan_deviation.cc
  bias_instability.cc
  code_draws.cc
  d435_depth.cc
  imu_model.cc
  low_light_camera.cc
  motion_blur.cc
  smallest_to_the_right.cc
  ziggurat_normal.cc)
target_include_directories(dve_sensors PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(dve_sensors PUBLIC dve_core dve_random dve_scenario_config Eigen3::Eigen
                      opencv_core PRIVATE opencv_imgproc)
# The per-pixel loops select between values they have already computed (inf and nan included)
# instead of branching; GCC vectorises such loops only when it may assume that floating-point
# operations do not trap. Results are unchanged: this allows no reassociation or contraction.
target_compile_options(dve_sensors PRIVATE -fno-trapping-math)
