dve_test(trajectory_test trajectory_test.cc LIBS dve_eval LABELS unit)
dve_test(metrics_test metrics_test.cc LIBS dve_eval LABELS unit)
dve_test(score_reference_test score_reference_test.cc LIBS dve_eval LABELS component)
dve_test(gnuplot_test gnuplot_test.cc LIBS dve_eval LABELS unit)
dve_test(nees_test nees_test.cc LIBS dve_eval dve_random LABELS unit)
dve_test(html_report_test html_report_test.cc LIBS dve_eval LABELS unit)
# `dve score`'s readers, one fuzz target per format (tests/sim/eval/trajectory_fuzz.cc).
dve_fuzz_target(trajectory_tum_fuzz trajectory_fuzz.cc LIBS dve_eval
                SEEDS tests/data/eval/fr2_desk_groundtruth.txt tests/data/eval/fr2_desk_ORB.txt
                      tests/data/eval/freiburg1_xyz-groundtruth.txt
                      tests/data/eval/freiburg1_xyz-rgbdslam.txt
                      tests/data/eval/rpg_V1_02/stamped_traj_estimate0.txt)
target_compile_definitions(trajectory_tum_fuzz PRIVATE DVE_FUZZ_FORMAT=kTum)
dve_fuzz_target(trajectory_euroc_fuzz trajectory_fuzz.cc LIBS dve_eval
                SEEDS tests/data/eval/euroc_V1_02_head.csv)
target_compile_definitions(trajectory_euroc_fuzz PRIVATE DVE_FUZZ_FORMAT=kEuroc)
