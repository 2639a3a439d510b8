# Trajectory scoring: association, alignment, ATE / relative error / drift, score reports.
add_library(dve_eval trajectory.cc association.cc alignment.cc metrics.cc score.cc gnuplot.cc figures.cc nees.cc html_report.cc)
target_include_directories(dve_eval PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(dve_eval PUBLIC dve_core PRIVATE nlohmann_json::nlohmann_json)
