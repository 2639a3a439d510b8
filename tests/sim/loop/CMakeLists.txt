dve_test(closed_loop_test closed_loop_test.cc LIBS dve_loop LABELS component)
