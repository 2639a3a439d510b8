# The `dve` command line. Each subcommand lives in its own file under dve/ and registers itself
# in main.cc.
add_subdirectory(feature_eval)

# The git commit is read at every build (not only at configure time), so --version stays true.
set(DVE_BUILD_INFO_HEADER ${CMAKE_CURRENT_BINARY_DIR}/generated/dve/build_info.h)
add_custom_target(dve_build_info
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DOUTPUT=${DVE_BUILD_INFO_HEADER}
          -DVERSION=${PROJECT_VERSION} -P ${PROJECT_SOURCE_DIR}/cmake/write_build_info.cmake
  BYPRODUCTS ${DVE_BUILD_INFO_HEADER}
  COMMENT "Stamping the git commit")

add_executable(dve
  dve/main.cc
  dve/version.cc
  dve/command_errors.cc
  dve/validate_command.cc
  dve/render_command.cc
  dve/score_command.cc
  dve/run_command.cc
  dve/progress_display.cc
  dve/study_command.cc
  dve/run_video.cc
  dve/bench_control_command.cc
  dve/bench_filter_command.cc
  dve/bench_features_command.cc
  dve/eval_features_command.cc
  dve/bench_sensors_command.cc
  dve/calibrate_command.cc
  dve/sensors_command.cc
  dve/sensor_scene.cc
  dve/dataset_commands.cc)
target_include_directories(dve PRIVATE ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_link_libraries(dve PRIVATE dve_scenario dve_render dve_eval dve_loop dve_run dve_dataset dve_study dve_mapping dve_estimator dve_random
                      dve_features dve_feature_eval dve_sensors dve_output
                      CLI11::CLI11 mujoco::mujoco opencv_core opencv_imgcodecs opencv_imgproc opencv_videoio
                      nlohmann_json::nlohmann_json)
# Tests call the binary by its path; keep it at a predictable place in the build tree.
add_dependencies(dve dve_build_info)
set_target_properties(dve PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
