dve_test(random_stream_test random_stream_test.cc LIBS dve_random LABELS unit)
