dve_test(dataset_files_test dataset_files_test.cc LIBS dve_dataset opencv_core LABELS unit)
# `dve replay`'s text readers, one fuzz target per format (tests/sim/dataset/dataset_reader_fuzz.cc).
dve_fuzz_target(dataset_euroc_fuzz dataset_reader_fuzz.cc LIBS dve_dataset
                SEEDS tests/data/dataset/euroc_imu_head.csv tests/data/dataset/euroc_cam0_head.csv
                      tests/data/dataset/euroc_groundtruth_head.csv)
target_compile_definitions(dataset_euroc_fuzz PRIVATE DVE_FUZZ_FORMAT=kEuroc)
dve_fuzz_target(dataset_tum_fuzz dataset_reader_fuzz.cc LIBS dve_dataset
                SEEDS tests/data/dataset/tum_accelerometer_head.txt
                      tests/data/dataset/tum_rgb_head.txt tests/data/dataset/tum_groundtruth_head.txt)
target_compile_definitions(dataset_tum_fuzz PRIVATE DVE_FUZZ_FORMAT=kTum)
