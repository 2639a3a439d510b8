dve_test(so3_test so3_test.cc LIBS dve_core dve_test_utilities LABELS unit)
dve_test(time_test time_test.cc LIBS dve_core LABELS unit)
dve_test(config_test config_test.cc LIBS dve_core LABELS unit)
dve_test(imu_flicker_test imu_flicker_test.cc LIBS dve_core LABELS unit)
