#pragma once

// A world model with the hexarotor, a lighting control and a renderer for the D435, for
// looking at the project's worlds from chosen poses.
#include <gtest/gtest.h>

#include <opencv2/core.hpp>
#include <opencv2/features2d.hpp>
#include <opencv2/imgproc.hpp>
#include <string>
#include <vector>

#include "sim/physics/plant.h"
#include "sim/render/lighting.h"
#include "sim/render/renderer.h"

namespace dve::testing {

class WorldView {
 public:
  explicit WorldView(const std::string& world)
      : plant_(Plant::Load({world, "models/hexarotor.xml"}, 1'000'000)),
        lighting_(plant_.mujoco().model()),
        renderer_(plant_.mujoco(), RenderConfig()) {
    cv::setNumThreads(1);
  }

  /// Renders the D435 with the vehicle at p_WB, level, heading yaw_deg, under `light`.
  RgbdFrame View(const Eigen::Vector3d& p_WB, double yaw_deg, const LightingConfig& light) {
    plant_.Reset(p_WB, Eigen::Quaterniond(Eigen::AngleAxisd(yaw_deg * M_PI / 180.0,
                                                            Eigen::Vector3d::UnitZ())));
    lighting_.Apply(light);
    return renderer_.Render();
  }

  Plant& plant() { return plant_; }

 private:
  Plant plant_;
  LightingControl lighting_;
  Renderer renderer_;
};

inline LightingConfig LightScale(double scale) {
  LightingConfig light;
  light.light_scale = scale;
  return light;
}

/// ORB keypoints (up to 2000) on the grey image.
inline int OrbKeypoints(const cv::Mat& bgr) {
  cv::Mat grey;
  cv::cvtColor(bgr, grey, cv::COLOR_BGR2GRAY);
  std::vector<cv::KeyPoint> keypoints;
  cv::ORB::create(2000)->detect(grey, keypoints);
  return static_cast<int>(keypoints.size());
}

/// Mean grey level [0, 255] of a BGR image.
inline double MeanIntensity(const cv::Mat& bgr) {
  cv::Mat grey;
  cv::cvtColor(bgr, grey, cv::COLOR_BGR2GRAY);
  return cv::mean(grey)[0];
}

}  // namespace dve::testing
