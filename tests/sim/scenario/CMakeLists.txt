dve_test(scenario_yaml_test scenario_yaml_test.cc LIBS dve_scenario yaml-cpp LABELS unit)
