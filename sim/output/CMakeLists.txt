# Result files and folders that appear whole or not at all (write, then rename).
add_library(dve_output atomic_file.cc)
target_include_directories(dve_output PUBLIC ${PROJECT_SOURCE_DIR})
