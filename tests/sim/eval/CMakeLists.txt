dve_test(trajectory_test trajectory_test.cc LIBS dve_eval LABELS unit)
dve_test(metrics_test metrics_test.cc LIBS dve_eval LABELS unit)
dve_test(score_reference_test score_reference_test.cc LIBS dve_eval LABELS component)
dve_test(gnuplot_test gnuplot_test.cc LIBS dve_eval LABELS unit)
