# Monte-Carlo studies: a study file expanded into runs, each run its own `dve run` process,
# resumable study folders, aggregation into success rates with Wilson intervals, Slurm arrays.
add_library(dve_study study_plan.cc study_folder.cc study_runner.cc study_statistics.cc
  study_report.cc slurm_submission.cc)
target_include_directories(dve_study PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(dve_study PUBLIC dve_run dve_scenario dve_eval dve_output
                      PRIVATE nlohmann_json::nlohmann_json)
