#include <cstdio>
#include <iostream>
#include <memory>
#include <stdexcept>
#include <string>

#include "sim/eval/figures.h"
#include "sim/eval/html_report.h"
#include "sim/eval/score.h"
#include "sim/output/atomic_file.h"
#include "tools/dve/commands.h"

namespace dve::cli {
namespace {

struct ScoreArguments {
  std::string gt_path;
  std::string est_path;
  std::string align = "se3";
  std::string format = "tum";
  std::string est_format = "tum";
  double max_difference_s = 0.02;
  double offset_s = 0.0;
  std::vector<double> lengths_m;
  std::string json_path;
  std::string plots_dir;
};

std::string Fixed(double value, int decimals) {
  char text[64];
  std::snprintf(text, sizeof text, "%.*f", decimals, value);
  return text;
}

eval::HtmlReport ScoreReport(const eval::Score& score, const ScoreArguments& args) {
  eval::HtmlReport report;
  report.title = "Trajectory score";
  report.facts = {"ground truth: " + args.gt_path, "estimate: " + args.est_path,
                  std::string("alignment: ") + eval::AlignmentName(score.options.alignment) +
                      ", " + std::to_string(score.pairs) + " matched pairs"};
  const eval::ErrorStatistics& ate = score.ate.translation_m;
  report.metrics = {{"ATE RMSE [m]", Fixed(ate.rmse, 6), "", true},
                    {"ATE mean / median / max [m]",
                     Fixed(ate.mean, 6) + " / " + Fixed(ate.median, 6) + " / " + Fixed(ate.max, 6),
                     "", true},
                    {"ATE rotation RMSE [deg]", Fixed(score.ate.rotation_deg.rmse, 4), "", true},
                    {"final drift [% of distance]", Fixed(score.drift.final_error_percent, 3),
                     "", true}};
  for (const eval::RelativeError& r : score.relative) {
    report.metrics.push_back({"relative error over " + Fixed(r.length_m, 2) + " m, mean [%]",
                              Fixed(r.translation_percent.mean, 3), "", true});
  }
  report.figures = {{"top_view.png", "Top view of ground truth and aligned estimate"},
                    {"axis_error.png", "Position error per axis over time"}};
  return report;
}

}  // namespace

void AddScoreCommand(CLI::App& app, int& exit_code) {
  CLI::App* command = app.add_subcommand(
      "score", "Score an estimated trajectory against ground truth: ATE, relative error, drift");
  auto args = std::make_shared<ScoreArguments>();
  command->add_option("ground_truth", args->gt_path, "Ground-truth trajectory file")->required();
  command->add_option("estimate", args->est_path, "Estimated trajectory file (TUM)")->required();
  command->add_option("--align", args->align, "Alignment: none, se3, sim3 or posyaw")
      ->capture_default_str();
  command->add_option("--format", args->format, "Ground-truth file format: tum or euroc")
      ->capture_default_str();
  command->add_option("--est-format", args->est_format, "Estimate file format: tum or euroc")
      ->capture_default_str();
  command->add_option("--max-diff", args->max_difference_s,
                      "Largest timestamp difference of a matched pair [s]")
      ->capture_default_str();
  command->add_option("--offset", args->offset_s, "Added to the estimate's timestamps [s]")
      ->capture_default_str();
  command->add_option("--lengths", args->lengths_m,
                      "Sub-trajectory lengths for relative error [m] (default: 10-50 % of the "
                      "ground-truth length)")
      ->delimiter(',');
  command->add_option("--json", args->json_path, "Also write the metrics as JSON to this file");
  command->add_option("--plots", args->plots_dir,
                      "Also draw top_view.png and axis_error.png, and write report.html showing "
                      "them with the metrics, into this existing folder");
  command->callback([args, &exit_code] {
    try {
      eval::ScoreOptions options;
      options.alignment = eval::ParseAlignment(args->align);
      options.max_difference_s = args->max_difference_s;
      options.offset_s = args->offset_s;
      options.relative_lengths_m = args->lengths_m;
      for (const double length : options.relative_lengths_m) {
        if (!(length > 0.0)) throw std::invalid_argument("--lengths: every length must be > 0");
      }
      const eval::Trajectory gt =
          eval::ReadTrajectory(args->gt_path, eval::ParseTrajectoryFormat(args->format));
      const eval::Trajectory est =
          eval::ReadTrajectory(args->est_path, eval::ParseTrajectoryFormat(args->est_format));
      const eval::Score score = eval::ScoreTrajectories(gt, est, options);
      std::cout << eval::FormatScore(score);
      if (!args->json_path.empty()) WriteFileAtomically(args->json_path, eval::ScoreToJson(score));
      if (!args->plots_dir.empty()) {
        const eval::MatchedTrajectories matched = eval::Match(
            gt, est, eval::Associate(gt, est, options.max_difference_s, options.offset_s));
        eval::DrawTopView(matched, score.ate.transform, args->plots_dir + "/top_view.png");
        eval::DrawAxisErrors(score.ate, args->plots_dir + "/axis_error.png");
        WriteFileAtomically(args->plots_dir + "/report.html",
                            eval::RenderHtmlReport(ScoreReport(score, *args)));
      }
      exit_code = kExitSuccess;
    } catch (const std::exception& e) {
      std::cerr << "dve score: " << e.what() << "\n";
      exit_code = kExitBadInput;
    }
  });
}

}  // namespace dve::cli
