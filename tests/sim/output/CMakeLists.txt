dve_test(atomic_file_test atomic_file_test.cc LIBS dve_output LABELS unit)
