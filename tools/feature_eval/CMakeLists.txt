# Scoring the front end on rendered frames with true poses (`dve eval-features` and the rendered
# feature tests): ground-truth correspondences, repeatability, matching precision and recall.
add_library(dve_feature_eval rendered_world.cc feature_eval.cc)
target_include_directories(dve_feature_eval PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(dve_feature_eval PUBLIC dve_features dve_render dve_physics dve_scenario_config
                      PRIVATE opencv_features2d opencv_imgproc)
