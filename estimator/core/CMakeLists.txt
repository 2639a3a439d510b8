# Time, geometry, measurement and estimate types shared by the estimator and the harness.
# Eigen, plus OpenCV's core module for the image container of RgbdFrame.
add_library(dve_core so3.cc config.cc imu_flicker.cc)
target_include_directories(dve_core PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(dve_core PUBLIC Eigen3::Eigen opencv_core)
