# Scenario config structs (plain structs with defaults and Validate, no YAML) and the strict
# YAML loading and writing of them: the only place yaml-cpp is used.
add_library(dve_scenario_config scenario_config.cc world_config.cc control_config.cc
  reference_config.cc camera_noise_config.cc depth_noise_config.cc assumed_sensors.cc)
# Relative model paths in scenarios resolve against the repository root (world_config.h).
target_compile_definitions(dve_scenario_config PRIVATE DVE_REPOSITORY_ROOT="${PROJECT_SOURCE_DIR}")
target_include_directories(dve_scenario_config PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(dve_scenario_config PUBLIC dve_core dve_features dve_filter)

add_library(dve_scenario yaml_archive.cc scenario_yaml.cc study_yaml.cc benchmark_yaml.cc
  kalibr_calibration.cc)
target_link_libraries(dve_scenario PUBLIC dve_scenario_config PRIVATE yaml-cpp)
