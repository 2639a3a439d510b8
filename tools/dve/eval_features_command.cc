// `dve eval-features SCENARIO.yaml`: the front end scored on rendered frames of the scenario's
// world, along a short forward-and-turning path from its start pose, at a sweep of light levels:
// OpenCV ORB, original BRAND (eq. 3 on single pixels, as the paper writes it, and on 9x9 box
// means, as BRAND smooths), modified BRAND (eq. 4), both box-mean tests again with every
// descriptor oriented by the true camera pose, and the detector with gamma = 1 (visual only),
// 0 (depth only) and 0.5 (multimodal). Ground truth: rendered depth and true camera poses; the
// colour is noise-free or, with --camera-noise, through the scenario's camera model. Writes
// eval_features.csv, eval_features.md and eval_features.png (gnuplot) to --out, with the
// resolved scenario.yaml beside them.
#include <opencv2/core/utility.hpp>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "estimator/features/feature_extractor.h"
#include "sim/random/random_stream.h"
#include "sim/scenario/scenario_yaml.h"
#include "sim/sensors/low_light_camera.h"
#include "sim/output/atomic_file.h"
#include "tools/dve/commands.h"
#include "tools/feature_eval/feature_eval.h"
#include "tools/feature_eval/rendered_world.h"

namespace dve::cli {
namespace {

struct EvalOptions {
  std::string scenario;
  std::string out = "eval_features";
  std::vector<double> lights = {1.0, 0.3, 0.1, 0.05, 0.02, 0.0};
  int frames = 6;
  double step_m = 0.05;        // 0.5 m/s at the paper's 10 Hz camera
  double yaw_step_deg = 2.0;   // 20 deg/s
  double tolerance_px = 3.0;
  int orb_features = 500;
  DescriptorMatchConfig match;  // how two frames' descriptors are matched
  bool camera_noise = false;    // colour through the scenario's camera model (sensors.camera)
};

struct Method {
  std::string name;
  std::string label;
  std::unique_ptr<FeatureExtractor> extractor;  // null: OpenCV ORB
  /// Describe the detected keypoints again, oriented by the true camera pose
  /// (TrueGravityAngle) instead of their measured orientation.
  bool true_orientation = false;
};

std::vector<Method> Methods(const FeaturesConfig& base) {
  std::vector<Method> methods;
  methods.push_back({"orb", "ORB (OpenCV, 500)", nullptr});
  const auto add = [&](const std::string& name, const std::string& label, double gamma,
                       const std::string& visual_test, bool true_orientation = false) {
    FeaturesConfig c = base;
    c.selection.gamma = gamma;
    c.brand.visual_test = visual_test;
    methods.push_back({name, label, std::make_unique<FeatureExtractor>(c), true_orientation});
  };
  add("brand_original", "original BRAND (eq. 3, pixels), gamma 0.5", 0.5, "pixel");
  add("brand_box", "BRAND (eq. 3, 9x9 means), gamma 0.5", 0.5, "patch_mean");
  add("brand_modified", "modified BRAND (eq. 4), gamma 0.5", 0.5, "patch_mean_dark_noise");
  add("brand_box_true_angle", "BRAND (eq. 3, 9x9 means), true orientation", 0.5, "patch_mean",
      true);
  add("brand_modified_true_angle", "modified BRAND (eq. 4), true orientation", 0.5,
      "patch_mean_dark_noise", true);
  add("gamma_1", "modified BRAND, gamma 1 (visual only)", 1.0, "patch_mean_dark_noise");
  add("gamma_0", "modified BRAND, gamma 0 (depth only)", 0.0, "patch_mean_dark_noise");
  return methods;
}

// The method's features of one view: ORB, or the front end's detections (described again at
// the true orientation where the method asks for it).
FeatureList FeaturesOf(Method& m, const RenderedView& view, int orb_features) {
  if (!m.extractor) return OrbFeatures(view.frame, orb_features);
  FeatureList detected = m.extractor->Extract(view.frame);
  if (!m.true_orientation) return detected;
  std::vector<Eigen::Vector2d> uv;
  for (const Feature& f : detected) uv.push_back(f.uv_px);
  FeatureList described = m.extractor->DescribeAt(view.frame, uv, TrueGravityAngle(view.X_WC));
  for (std::size_t i = 0; i < described.size(); ++i) {
    described[i].modality = detected[i].modality;
    described[i].score = detected[i].score;
  }
  return described;
}

struct Row {
  double light;
  std::string method;
  ScoreTotals totals;
  int frames;
};

std::string Fixed(double value, int digits) {
  char text[32];
  std::snprintf(text, sizeof text, "%.*f", digits, value);
  return text;
}

void WriteCsv(const std::string& path, const std::vector<Row>& rows) {
  std::ostringstream out;
  out << "light_scale,method,frame_pairs,features_per_frame,transferable,repeated,matches,correct,"
         "repeatability,precision,recall\n";
  for (const Row& r : rows) {
    const PairScore& s = r.totals.sum;
    out << r.light << "," << r.method << "," << r.totals.pairs << ","
        << Fixed(static_cast<double>(s.features_a) / std::max(1, r.totals.pairs), 1) << ","
        << s.transferable << "," << s.repeated << "," << s.matches << "," << s.correct << ","
        << Fixed(r.totals.Repeatability(), 4) << "," << Fixed(r.totals.Precision(), 4) << ","
        << Fixed(r.totals.Recall(), 4) << "\n";
  }
  WriteFileAtomically(path, out.str());
}

void WriteMarkdown(const std::string& path, const std::vector<Row>& rows,
                   const std::vector<Method>& methods, const EvalOptions& o) {
  std::ostringstream out;
  out << "# dve eval-features: " << o.scenario << "\n\n"
      << o.frames << " frames along a path from the start pose (" << o.step_m << " m forward and "
      << o.yaw_step_deg << " deg yaw per frame), consecutive pairs, true correspondences from "
      << "rendered depth and true poses, tolerance " << o.tolerance_px << " px; colour "
      << (o.camera_noise ? "through the scenario's camera model" : "noise-free") << "; nearest "
      << "neighbours within " << o.match.max_distance << " bits, ratio " << o.match.ratio
      << (o.match.cross_check ? ", cross-checked" : ", not cross-checked") << ".\n"
      << "Each cell: precision / recall / repeatability (features per frame).\n\n| light |";
  for (const Method& m : methods) out << " " << m.label << " |";
  out << "\n|---|";
  for (std::size_t i = 0; i < methods.size(); ++i) out << "---|";
  out << "\n";
  for (std::size_t i = 0; i < rows.size(); i += methods.size()) {
    out << "| " << rows[i].light << " |";
    for (std::size_t j = 0; j < methods.size(); ++j) {
      const Row& r = rows[i + j];
      out << " " << Fixed(r.totals.Precision(), 2) << " / " << Fixed(r.totals.Recall(), 2) << " / "
          << Fixed(r.totals.Repeatability(), 2) << " ("
          << Fixed(static_cast<double>(r.totals.sum.features_a) / std::max(1, r.totals.pairs), 0)
          << ") |";
    }
    out << "\n";
  }
  WriteFileAtomically(path, out.str());
}

// Precision and recall against light level, one line per method (log x; light 0 drawn at 0.01).
bool WritePlot(const std::string& dir, const std::vector<Row>& rows,
               const std::vector<Method>& methods) {
  const std::string data = dir + "/eval_features_plot.dat";
  std::ofstream out(data);
  for (std::size_t j = 0; j < methods.size(); ++j) {
    out << "# " << methods[j].name << "\n";
    for (std::size_t i = j; i < rows.size(); i += methods.size()) {
      out << std::max(rows[i].light, 0.01) << " " << rows[i].totals.Precision() << " "
          << rows[i].totals.Recall() << "\n";
    }
    out << "\n\n";
  }
  out.close();
  const std::string script = dir + "/eval_features_plot.gp";
  std::ofstream gp(script);
  const std::string png = dir + "/eval_features.png";
  gp << "set terminal pngcairo size 1100,450 noenhanced\nset output '" << PartialPath(png).string()
     << "'\nset logscale x\nset xrange [0.008:1.2]\nset yrange [0:1.05]\n"
        "set xlabel 'light scale (0 drawn at 0.01)'\nset key bottom right font ',9'\n"
        "set multiplot layout 1,2\nset title 'matching precision'\nplot ";
  for (std::size_t j = 0; j < methods.size(); ++j) {
    gp << (j ? ", " : "") << "'" << data << "' index " << j << " using 1:2 with linespoints title '"
       << methods[j].label << "'";
  }
  gp << "\nset title 'matching recall'\nplot ";
  for (std::size_t j = 0; j < methods.size(); ++j) {
    gp << (j ? ", " : "") << "'" << data << "' index " << j << " using 1:3 with linespoints title '"
       << methods[j].label << "'";
  }
  gp << "\nunset multiplot\nset output\n";
  gp.close();
  if (std::system(("gnuplot '" + script + "' 2>&1").c_str()) != 0) return false;
  CommitPartialFile(png);
  return true;
}

int RunEval(const EvalOptions& o) {
  cv::setNumThreads(1);
  const Scenario scenario = LoadScenarioFile(o.scenario);
  RenderedWorld world(scenario);
  std::vector<Method> methods = Methods(scenario.estimator.features);
  const double yaw0 = scenario.world.start_yaw_deg * M_PI / 180.0;

  std::vector<Row> rows;
  for (const double light : o.lights) {
    LightingConfig lighting = scenario.world.lighting;
    lighting.light_scale = light;
    std::vector<RenderedView> views;
    for (int k = 0; k < o.frames; ++k) {
      const double yaw = yaw0 + k * o.yaw_step_deg * M_PI / 180.0;
      const Eigen::Vector3d p =
          scenario.world.start_p_WB + k * o.step_m * Eigen::Vector3d(std::cos(yaw0), std::sin(yaw0), 0);
      views.push_back(world.Render(p, yaw, lighting));
    }
    if (o.camera_noise) {
      // The same noisy frames for every method: one stream per light level.
      const LowLightCamera camera(scenario.sensors.camera, views.front().light_level);
      RandomStream stream(scenario.seed, "eval_features_camera_" + std::to_string(light));
      for (RenderedView& v : views) v.frame.color = camera.Apply(v.render_bgr, stream).bgr;
    }
    for (Method& m : methods) {
      std::vector<FeatureList> features;
      for (const RenderedView& v : views) features.push_back(FeaturesOf(m, v, o.orb_features));
      Row row{light, m.name, {}, o.frames};
      for (int k = 0; k + 1 < o.frames; ++k) {
        row.totals.Add(ScorePair({&views[k].frame, views[k].X_WC},
                                 {&views[k + 1].frame, views[k + 1].X_WC}, features[k],
                                 features[k + 1], o.match, o.tolerance_px));
      }
      std::printf("light %-5g %-26s precision %.3f  recall %.3f  repeatability %.3f  "
                  "(%d matches)\n",
                  light, m.name.c_str(), row.totals.Precision(), row.totals.Recall(),
                  row.totals.Repeatability(), row.totals.sum.matches);
      rows.push_back(std::move(row));
    }
  }
  std::filesystem::create_directories(o.out);
  WriteFileAtomically(o.out + "/scenario.yaml", ScenarioToYaml(scenario));
  WriteCsv(o.out + "/eval_features.csv", rows);
  WriteMarkdown(o.out + "/eval_features.md", rows, methods, o);
  if (!WritePlot(o.out, rows, methods)) {
    std::cerr << "dve eval-features: gnuplot failed to draw " << o.out << "/eval_features.png\n";
    return kExitBadInput;
  }
  std::printf("wrote %s/eval_features.{csv,md,png} and scenario.yaml\n", o.out.c_str());
  return kExitSuccess;
}

}  // namespace

void AddEvalFeaturesCommand(CLI::App& app, int& exit_code) {
  CLI::App* command = app.add_subcommand(
      "eval-features",
      "Score ORB, original and modified BRAND and the detector's gamma on rendered frames over a "
      "light sweep");
  auto o = std::make_shared<EvalOptions>();
  command->add_option("scenario", o->scenario, "Scenario YAML file")->required();
  command->add_option("--out", o->out, "Output folder")->capture_default_str();
  command->add_option("--lights", o->lights, "Light scales to sweep")
      ->check(CLI::Range(0.0, 100.0))
      ->capture_default_str();
  command->add_option("--frames", o->frames, "Frames along the path")
      ->check(CLI::Range(2, 1000))
      ->capture_default_str();
  command->add_option("--step-m", o->step_m, "Forward motion per frame [m]")
      ->check(CLI::Range(0.0, 10.0))
      ->capture_default_str();
  command->add_option("--yaw-step-deg", o->yaw_step_deg, "Yaw per frame [deg]")
      ->check(CLI::Range(-90.0, 90.0))
      ->capture_default_str();
  command->add_option("--tolerance-px", o->tolerance_px, "Correct-match distance [px]")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  command->add_option("--max-distance", o->match.max_distance,
                      "Largest accepted Hamming distance [bits of 256]")
      ->check(CLI::Range(0, 256))
      ->capture_default_str();
  command->add_option("--ratio", o->match.ratio,
                      "Ratio test: best < ratio * second best (1: off)")
      ->check(CLI::Range(0.01, 1.0))
      ->capture_default_str();
  command->add_flag("!--no-cross-check", o->match.cross_check,
                    "Keep nearest neighbours that are not mutual");
  command->add_flag("--camera-noise", o->camera_noise,
                    "Pass the colour images through the scenario's camera model (sensors.camera; "
                    "depth stays noise-free)");
  command->callback([o, &exit_code] {
    try {
      exit_code = RunEval(*o);
    } catch (const ScenarioError& e) {
      std::cerr << e.what() << "\n";
      exit_code = kExitBadInput;
    }
  });
}

}  // namespace dve::cli
