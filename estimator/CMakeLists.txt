# The estimator facade: IMU samples and RGB-D frames in, X_WB with covariance out.
add_library(dve_estimator estimator.cc)
target_link_libraries(dve_estimator PUBLIC dve_filter dve_features)
