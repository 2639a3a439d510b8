dve_test(depth_score_test depth_score_test.cc LIBS dve_features LABELS unit)
