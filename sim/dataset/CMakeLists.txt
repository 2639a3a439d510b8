# Datasets for other estimators and from recorded data: EuRoC/ASL, TUM RGB-D and ROS 1 bag
# writers and readers, the export of a scenario's sensor streams, and the replay of a dataset
# through the estimator.
find_package(OpenSSL REQUIRED)
add_library(dve_dataset dataset.cc dataset_files.cc manifest.cc text_table.cc file_frames.cc exact_depth.cc
  euroc_writer.cc tum_writer.cc rosbag_writer.cc euroc_reader.cc tum_reader.cc rosbag_reader.cc
  export_scenario.cc export_benchmark.cc replay.cc)
target_include_directories(dve_dataset PUBLIC ${PROJECT_SOURCE_DIR})
# Debian's rosbag_storage (ROS 1) needs these headers of its ROS 2 pluginlib beyond
# /usr/include (research: rosbag_from_debian.md).
target_include_directories(dve_dataset SYSTEM PRIVATE /usr/include/pluginlib
  /usr/include/class_loader /usr/include/rcpputils /usr/include/rcutils
  /usr/include/ament_index_cpp)
target_link_libraries(dve_dataset PUBLIC dve_run dve_loop dve_scenario dve_world
  PRIVATE dve_output opencv_core opencv_imgcodecs opencv_imgproc nlohmann_json::nlohmann_json
          OpenSSL::Crypto rosbag_storage roscpp_serialization rostime cpp_common
          console_bridge boost_filesystem class_loader)
