# 3-D maps along a run: OctoMap fusion of depth images at camera poses, nearest-neighbour map
# error (nanoflann), PLY / OctoMap files and the map figure.
add_library(dve_mapping occupancy_map.cc map_error.cc map_files.cc map_figure.cc run_maps.cc)
target_include_directories(dve_mapping PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(dve_mapping PUBLIC dve_core dve_scenario_config opencv_core
                      PRIVATE dve_eval dve_output octomap octomath nanoflann::nanoflann opencv_imgproc)
