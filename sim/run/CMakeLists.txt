# A run as a library call: the closed loop to its end or its early stop, scored against the
# scenario's criteria, its run directory and result.json (the one result schema).
add_library(dve_run run_outcome.cc run_result.cc run_output.cc run_scenario.cc)
target_include_directories(dve_run PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(dve_run PUBLIC dve_loop dve_eval dve_mapping dve_output dve_scenario
                      dve_world
                      PRIVATE opencv_core nlohmann_json::nlohmann_json)
