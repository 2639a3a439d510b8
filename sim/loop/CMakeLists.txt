# The closed loop: integer multi-rate clock, the ordered step function and its variants, and
# the recorder that writes a run directory.
add_library(dve_loop clock.cc closed_loop.cc estimate_feedback.cc motion_stage.cc
  onboard_estimation.cc onboard_sensing.cc onboard_sensors.cc state_feedback.cc
  pass_criteria.cc run_recorder.cc track_audit.cc vehicle_geometry.cc)
target_include_directories(dve_loop PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(dve_loop PUBLIC dve_control dve_physics dve_render dve_sensors
                      dve_estimator dve_scenario_config
                      PRIVATE dve_output opencv_imgproc nlohmann_json::nlohmann_json)
