dve_test(scenario_yaml_test scenario_yaml_test.cc LIBS dve_scenario yaml-cpp LABELS unit)
dve_test(sensor_noise_config_test sensor_noise_config_test.cc LIBS dve_scenario LABELS unit)
dve_test(world_config_test world_config_test.cc LIBS dve_scenario LABELS unit)
