dve_test(scenario_yaml_test scenario_yaml_test.cc LIBS dve_scenario yaml-cpp LABELS unit)
dve_test(control_config_test control_config_test.cc LIBS dve_scenario LABELS unit)
dve_test(reference_config_test reference_config_test.cc LIBS dve_scenario LABELS unit)
dve_test(estimator_config_test estimator_config_test.cc LIBS dve_scenario LABELS unit)
dve_test(sensor_noise_config_test sensor_noise_config_test.cc LIBS dve_scenario LABELS unit)
dve_test(world_config_test world_config_test.cc LIBS dve_scenario LABELS unit)
dve_test(scenario_override_test scenario_override_test.cc LIBS dve_scenario LABELS unit)
dve_test(study_yaml_test study_yaml_test.cc LIBS dve_scenario LABELS unit)
dve_fuzz_target(scenario_yaml_fuzz scenario_yaml_fuzz.cc LIBS dve_scenario
                SEEDS scenarios/rectangle_flight_lowlight.yaml scenarios/rectangle_flight_dark.yaml
                      scenarios/dark_room_handheld.yaml scenarios/dark_room_handheld_path.yaml
                      scenarios/rectangle_flight_truth.yaml)
dve_test(assumed_sensors_test assumed_sensors_test.cc LIBS dve_scenario LABELS unit)
dve_fuzz_target(study_yaml_fuzz study_yaml_fuzz.cc LIBS dve_scenario
                SEEDS scenarios/studies/seed_robustness.yaml scenarios/studies/darkness_sweep.yaml
                      tests/data/studies/six_runs.yaml)
dve_test(kalibr_calibration_test kalibr_calibration_test.cc LIBS dve_scenario dve_core LABELS unit)
dve_test(benchmark_yaml_test benchmark_yaml_test.cc LIBS dve_scenario LABELS unit)
