# Root seed, named child streams and the project's own samplers.
add_library(dve_random four_lane_stream.cc random_stream.cc)
target_include_directories(dve_random PUBLIC ${PROJECT_SOURCE_DIR})
