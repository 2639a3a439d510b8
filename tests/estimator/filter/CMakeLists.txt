dve_test(jacobian_test jacobian_test.cc LIBS dve_filter dve_test_utilities LABELS unit)
dve_test(filter_config_test filter_config_test.cc LIBS dve_filter LABELS unit)
dve_test(consensus_test consensus_test.cc LIBS dve_filter LABELS unit)
