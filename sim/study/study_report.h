#pragma once

#include <array>
#include <string>
#include <vector>

#include "sim/run/run_outcome.h"
#include "sim/study/study_folder.h"
#include "sim/study/study_statistics.h"

namespace dve {

/// One cell of a study, aggregated over its seeds.
struct CellStatistics {
  StudyCell cell;
  int n = 0;          ///< runs with a result
  int planned = 0;    ///< runs the plan has
  int successes = 0;  ///< outcome pass
  double success_rate = 0.0;
  WilsonInterval interval;
  std::array<int, std::size(kAllOutcomes)> outcome_counts{};  ///< in kAllOutcomes order
  /// Over the runs that reached their duration (pass or criteria_missed): diverged, lost and
  /// crashed runs stopped early, and their scores up to the stop would mix two questions.
  SampleSummary ate_m, drift_percent, tracking_m;
  /// The values summarised above, in plan order (for the box plots).
  std::vector<double> ate_values_m, drift_values_percent, tracking_values_m;
  /// Per-run 90th percentiles of the map's accuracy and completeness (runs that built maps).
  SampleSummary map_accuracy_p90_m, map_completeness_p90_m;
  /// When the runs that diverged or were lost stopped [s].
  SampleSummary failure_t_s;
  bool meets_criteria = true;  ///< success_rate >= the study's success_rate_min
};

struct StudyStatistics {
  StudyManifest manifest;
  std::vector<CellStatistics> cells;
  int missing = 0;  ///< planned runs without a result
  bool meets_criteria() const;
};

/// Reads every run's result.json in the study folder and aggregates them per cell.
StudyStatistics AggregateStudy(const std::string& out_dir);

/// Writes study.csv (one row per cell), study.md, study_boxplots.png (box plots of ATE, final drift
/// and tracking error per cell: one box per sweep value of the first axis, one series per value
/// of the others) and study.html into the study folder, each atomically.
void WriteStudyReport(const StudyStatistics& statistics, const std::string& out_dir);

/// The study's markdown table, as written to study.md.
std::string StudyMarkdown(const StudyStatistics& statistics);

}  // namespace dve
