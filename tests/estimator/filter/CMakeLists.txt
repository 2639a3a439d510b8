dve_test(jacobian_test jacobian_test.cc LIBS dve_filter dve_test_utilities LABELS unit)
