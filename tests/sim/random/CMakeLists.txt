dve_test(random_stream_test random_stream_test.cc LIBS dve_random LABELS unit)
dve_test(four_lane_stream_test four_lane_stream_test.cc LIBS dve_random LABELS unit)
