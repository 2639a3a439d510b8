#pragma once

#include <string>
#include <vector>

/// A self-contained report.html for a run or a study: a metrics table (with the pass criteria
/// when there are any) and the figures beside it, referenced by relative file name.
namespace dve::eval {

struct ReportMetric {
  std::string name;       ///< e.g. "ATE RMSE (posyaw) [m]"
  std::string value;      ///< formatted value
  std::string criterion;  ///< e.g. "<= 0.10"; empty when the metric has none
  bool passed = true;     ///< meaningful only with a criterion
};

struct ReportFigure {
  std::string file;     ///< PNG or MP4 file name relative to the report
  std::string caption;
};

struct HtmlReport {
  std::string title;
  std::vector<std::string> facts;  ///< lines under the title: scenario, seed, build, ...
  std::vector<ReportMetric> metrics;
  std::vector<ReportFigure> figures;
};

/// The report as HTML text; every string is escaped.
std::string RenderHtmlReport(const HtmlReport& report);

}  // namespace dve::eval
