# The `dve` command line. Each subcommand lives in its own file under dve/ and registers itself
# in main.cc.
configure_file(dve/build_info.h.in ${CMAKE_CURRENT_BINARY_DIR}/generated/dve/build_info.h @ONLY)

add_executable(dve
  dve/main.cc
  dve/version.cc
  dve/validate_command.cc
  dve/render_command.cc
  dve/bench_sensors_command.cc
  dve/calibrate_command.cc
  dve/sensors_command.cc
  dve/sensor_scene.cc)
target_include_directories(dve PRIVATE ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_link_libraries(dve PRIVATE dve_scenario dve_render dve_sensors CLI11::CLI11 mujoco::mujoco opencv_core
                      opencv_imgcodecs opencv_imgproc nlohmann_json::nlohmann_json)
# Tests call the binary by its path; keep it at a predictable place in the build tree.
set_target_properties(dve PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
