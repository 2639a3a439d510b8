#include "sim/study/study_report.h"

#include <cmath>
#include <cstdio>
#include <map>
#include <sstream>

#include "sim/eval/gnuplot.h"
#include "sim/eval/html_report.h"
#include "sim/output/atomic_file.h"

namespace dve {
namespace {

std::string Number(double value, int decimals) {
  if (!std::isfinite(value)) return "";
  char text[64];
  std::snprintf(text, sizeof text, "%.*f", decimals, value);
  return text;
}

std::string CsvField(const std::string& text) {
  if (text.find_first_of(",\"\n") == std::string::npos) return text;
  std::string quoted = "\"";
  for (char c : text) quoted += c == '"' ? std::string("\"\"") : std::string(1, c);
  return quoted + "\"";
}

bool RanToTheEnd(RunOutcome o) {
  return o == RunOutcome::kPass || o == RunOutcome::kCriteriaMissed;
}

std::string Csv(const StudyStatistics& statistics) {
  std::ostringstream out;
  const std::vector<std::pair<std::string, std::string>>& axes =
      statistics.cells.empty() ? std::vector<std::pair<std::string, std::string>>{}
                               : statistics.cells.front().cell.sweep_values;
  out << "cell,scenario";
  for (const auto& axis : axes) out << "," << CsvField(axis.first);
  out << ",n,planned,successes,success_rate,wilson_low,wilson_high";
  for (RunOutcome o : kAllOutcomes) out << ",rate_" << OutcomeName(o);
  out << ",ate_median_m,ate_mean_m,ate_p90_m,drift_median_percent,drift_mean_percent,"
         "drift_p90_percent,tracking_median_m,tracking_mean_m,tracking_p90_m,"
         "failure_t_median_s,map_accuracy_p90_median_m,map_completeness_p90_median_m,"
         "criteria_met\n";
  for (const CellStatistics& c : statistics.cells) {
    out << c.cell.id << "," << CsvField(c.cell.scenario_name);
    for (const auto& value : c.cell.sweep_values) out << "," << CsvField(value.second);
    out << "," << c.n << "," << c.planned << "," << c.successes << ","
        << Number(c.success_rate, 4) << "," << Number(c.interval.low, 4) << ","
        << Number(c.interval.high, 4);
    for (std::size_t o = 0; o < c.outcome_counts.size(); ++o) {
      out << "," << Number(c.n > 0 ? static_cast<double>(c.outcome_counts[o]) / c.n : NAN, 4);
    }
    for (const SampleSummary* s : {&c.ate_m, &c.drift_percent, &c.tracking_m}) {
      out << "," << Number(s->median, 4) << "," << Number(s->mean, 4) << ","
          << Number(s->p90, 4);
    }
    out << "," << Number(c.failure_t_s.median, 2) << "," << Number(c.map_accuracy_p90_m.median, 4)
        << "," << Number(c.map_completeness_p90_m.median, 4) << ","
        << (c.meets_criteria ? "yes" : "no") << "\n";
  }
  return out.str();
}

// Box plots of one metric per cell: x is the first sweep axis' value, one series per
// combination of the rest (scenario and other axes).
eval::PlotPanel BoxPanel(const StudyStatistics& statistics,
                         const std::map<int, std::vector<double>>& values, const std::string& title,
                         const std::string& y_label) {
  eval::PlotPanel panel{title, "", y_label, {}};
  std::vector<std::string> x_values, groups;
  std::vector<std::pair<int, int>> position;  // (x index, group index) per cell
  for (const CellStatistics& c : statistics.cells) {
    std::string x = c.cell.sweep_values.empty() ? c.cell.id : c.cell.sweep_values.front().second;
    std::string group = c.cell.scenario_name;
    for (std::size_t a = 1; a < c.cell.sweep_values.size(); ++a) {
      group += " " + ShortKey(c.cell.sweep_values[a].first) + "=" + c.cell.sweep_values[a].second;
    }
    const auto index_of = [](std::vector<std::string>& list, const std::string& item) {
      for (std::size_t i = 0; i < list.size(); ++i) {
        if (list[i] == item) return static_cast<int>(i);
      }
      list.push_back(item);
      return static_cast<int>(list.size() - 1);
    };
    position.emplace_back(index_of(x_values, x), index_of(groups, group));
  }
  if (!statistics.cells.empty() && !statistics.cells.front().cell.sweep_values.empty()) {
    panel.x_label = statistics.cells.front().cell.sweep_values.front().first;
  }
  for (std::size_t i = 0; i < x_values.size(); ++i) panel.x_tics.emplace_back(i + 1.0, x_values[i]);
  const double width = 0.8 / static_cast<double>(groups.size());
  // One series holds one box per x: gnuplot's boxplot splits a series by its x column when the
  // x values differ, so each (x, group) box is its own series, titled only at its first box.
  std::vector<eval::PlotSeries> boxes;
  std::vector<bool> titled(groups.size(), false);
  for (std::size_t i = 0; i < statistics.cells.size(); ++i) {
    const auto it = values.find(static_cast<int>(i));
    if (it == values.end() || it->second.empty()) continue;
    const auto [x, g] = position[i];
    eval::PlotSeries box;
    box.style = "boxplot lc " + std::to_string(g + 1);
    box.title = titled[g] ? "" : groups[g];
    titled[g] = true;
    const double at = x + 1.0 + (static_cast<double>(g) - (groups.size() - 1) / 2.0) * width;
    for (double v : it->second) {
      box.x.push_back(at);
      box.y.push_back(v);
    }
    boxes.push_back(std::move(box));
  }
  panel.series = std::move(boxes);
  return panel;
}

}  // namespace

bool StudyStatistics::meets_criteria() const {
  for (const CellStatistics& c : cells) {
    if (!c.meets_criteria) return false;
  }
  return true;
}

StudyStatistics AggregateStudy(const std::string& out_dir) {
  StudyStatistics statistics;
  statistics.manifest = ReadStudyManifest(out_dir);
  const StudyManifest& m = statistics.manifest;
  statistics.cells.resize(m.cells.size());
  std::vector<std::vector<double>> ate(m.cells.size()), drift(m.cells.size()),
      tracking(m.cells.size()), failure_t(m.cells.size()), map_accuracy(m.cells.size()),
      map_completeness(m.cells.size());
  for (std::size_t i = 0; i < m.cells.size(); ++i) statistics.cells[i].cell = m.cells[i];
  for (const PlannedRun& run : m.runs) {
    CellStatistics& c = statistics.cells[run.cell];
    ++c.planned;
    const std::optional<RunResult> result = FinishedResult(out_dir, m, run);
    if (!result) {
      ++statistics.missing;
      continue;
    }
    ++c.n;
    for (std::size_t o = 0; o < std::size(kAllOutcomes); ++o) {
      if (kAllOutcomes[o] == result->outcome) ++c.outcome_counts[o];
    }
    if (result->passed()) ++c.successes;
    if (RanToTheEnd(result->outcome)) {
      const RunMetrics& r = result->metrics;
      if (std::isfinite(r.ate_rmse_m)) ate[run.cell].push_back(r.ate_rmse_m);
      if (std::isfinite(r.final_drift_percent)) drift[run.cell].push_back(r.final_drift_percent);
      if (std::isfinite(r.tracking_rms_m)) tracking[run.cell].push_back(r.tracking_rms_m);
      if (std::isfinite(r.map_accuracy_p90_m)) map_accuracy[run.cell].push_back(r.map_accuracy_p90_m);
      if (std::isfinite(r.map_completeness_p90_m)) {
        map_completeness[run.cell].push_back(r.map_completeness_p90_m);
      }
    } else if (result->outcome == RunOutcome::kDiverged || result->outcome == RunOutcome::kLost) {
      failure_t[run.cell].push_back(result->end_t_s);
    }
  }
  for (std::size_t i = 0; i < statistics.cells.size(); ++i) {
    CellStatistics& c = statistics.cells[i];
    c.success_rate = c.n > 0 ? static_cast<double>(c.successes) / c.n : 0.0;
    c.interval = Wilson95(c.successes, c.n);
    c.ate_m = Summarise(ate[i]);
    c.drift_percent = Summarise(drift[i]);
    c.tracking_m = Summarise(tracking[i]);
    c.ate_values_m = std::move(ate[i]);
    c.drift_values_percent = std::move(drift[i]);
    c.tracking_values_m = std::move(tracking[i]);
    c.failure_t_s = Summarise(failure_t[i]);
    c.map_accuracy_p90_m = Summarise(map_accuracy[i]);
    c.map_completeness_p90_m = Summarise(map_completeness[i]);
    c.meets_criteria = c.success_rate >= m.success_rate_min;
  }
  return statistics;
}

std::string StudyMarkdown(const StudyStatistics& statistics) {
  std::ostringstream out;
  out << "| cell | n | success rate [95 % Wilson] | pass / missed / diverged / lost / crashed / "
         "timeout / error | ATE median / p90 [m] | drift median [%] | tracking median [m] |"
         " map accuracy p90, median [m] | criteria |\n"
         "| --- | --- | --- | --- | --- | --- | --- | --- | --- |\n";
  for (const CellStatistics& c : statistics.cells) {
    out << "| " << c.cell.label << " | " << c.n << " | " << Number(c.success_rate, 2) << " ["
        << Number(c.interval.low, 2) << ", " << Number(c.interval.high, 2) << "] | ";
    for (std::size_t o = 0; o < c.outcome_counts.size(); ++o) {
      out << (o ? " / " : "") << c.outcome_counts[o];
    }
    out << " | " << Number(c.ate_m.median, 3) << " / " << Number(c.ate_m.p90, 3) << " | "
        << Number(c.drift_percent.median, 2) << " | " << Number(c.tracking_m.median, 3) << " | "
        << Number(c.map_accuracy_p90_m.median, 3) << " | "
        << (c.meets_criteria ? "met" : "MISSED") << " |\n";
  }
  return out.str();
}

void WriteStudyReport(const StudyStatistics& statistics, const std::string& out_dir) {
  const StudyManifest& m = statistics.manifest;
  WriteFileAtomically(out_dir + "/study.csv", Csv(statistics));
  std::ostringstream md;
  md << "# Study " << m.name << "\n\n"
     << "Study file `" << m.study_file << "` (hash " << m.study_hash << "), build "
     << m.build_id << ". Success: outcome `pass`. Scores are over the runs that reached their "
     << "duration.";
  if (m.success_rate_min > 0.0) md << " Criterion: success rate >= " << m.success_rate_min << ".";
  md << "\n\n" << StudyMarkdown(statistics);
  WriteFileAtomically(out_dir + "/study.md", md.str());

  // The samples AggregateStudy kept, by cell index.
  std::map<int, std::vector<double>> ate, drift, tracking;
  for (const CellStatistics& c : statistics.cells) {
    if (!c.ate_values_m.empty()) ate[c.cell.index] = c.ate_values_m;
    if (!c.drift_values_percent.empty()) drift[c.cell.index] = c.drift_values_percent;
    if (!c.tracking_values_m.empty()) tracking[c.cell.index] = c.tracking_values_m;
  }
  std::vector<eval::PlotPanel> panels = {
      BoxPanel(statistics, ate, "ATE RMSE (posyaw) of the runs that reached their end", "ATE [m]"),
      BoxPanel(statistics, drift, "Final drift", "drift [% of distance]")};
  if (!tracking.empty()) {
    panels.push_back(BoxPanel(statistics, tracking, "Tracking error", "tracking RMS [m]"));
  }
  eval::RenderPng(panels, out_dir + "/study_boxplots.png", 1000, 450);

  eval::HtmlReport report;
  report.title = "Study " + m.name;
  report.facts = {"study file: " + m.study_file + " (hash " + m.study_hash + ")",
                  "build: " + m.build_id,
                  std::to_string(m.runs.size()) + " runs in " + std::to_string(m.cells.size()) +
                      " cells; success = outcome pass; Wilson 95 % intervals"};
  for (const CellStatistics& c : statistics.cells) {
    report.metrics.push_back(
        {c.cell.label + ": success rate (n " + std::to_string(c.n) + ")",
         Number(c.success_rate, 2) + " [" + Number(c.interval.low, 2) + ", " +
             Number(c.interval.high, 2) + "], ATE median " + Number(c.ate_m.median, 3) + " m",
         m.success_rate_min > 0.0 ? ">= " + Number(m.success_rate_min, 2) : "",
         c.meets_criteria});
  }
  report.figures = {{"study_boxplots.png", "ATE, final drift and tracking error per cell"}};
  WriteFileAtomically(out_dir + "/study.html", eval::RenderHtmlReport(report));
}

}  // namespace dve
