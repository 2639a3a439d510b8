dve_test(study_statistics_test study_statistics_test.cc LIBS dve_study LABELS unit)
dve_test(study_plan_test study_plan_test.cc LIBS dve_study LABELS unit)
