# Generated worlds: procedural dark rooms (world.generator) written as MJCF beside a run.
add_library(dve_world room_generator.cc)
target_include_directories(dve_world PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(dve_world PUBLIC dve_core dve_scenario_config Eigen3::Eigen
                      PRIVATE dve_control dve_random dve_output)
