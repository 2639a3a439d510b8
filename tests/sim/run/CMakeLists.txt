dve_test(run_scenario_test run_scenario_test.cc LIBS dve_run dve_scenario LABELS scenario)
