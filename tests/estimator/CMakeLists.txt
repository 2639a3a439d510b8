dve_test(estimator_scenario_test estimator_scenario_test.cc
         LIBS dve_estimator dve_random dve_test_utilities LABELS scenario)
dve_test(estimator_consistency_test estimator_consistency_test.cc
         LIBS dve_estimator dve_random dve_test_utilities LABELS scenario slow)
dve_test(estimator_test estimator_test.cc
         LIBS dve_estimator dve_random dve_test_utilities LABELS unit)
dve_test(feature_front_end_test feature_front_end_test.cc LIBS dve_estimator LABELS unit)
target_link_libraries(feature_front_end_test PRIVATE opencv_imgproc)
