#pragma once

// Ray-cast RGB-D frames of a small analytic world, made in code for the front-end tests and
// `dve bench features`: a floor (z = 0), a back wall (y = wall_y) and one axis-aligned box
// standing on the floor. World W is z up. Depth is exact planar depth along C's optical axis; colour is a procedural texture fixed
// to world points (so it moves with the geometry between views) times a light scale, or black.
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <opencv2/core.hpp>
#include <vector>

#include "estimator/core/measurements.h"

namespace dve::testing {

struct SyntheticWorld {
  double wall_y_m = 5.0;                                  ///< back wall plane y = wall_y [m]
  Eigen::Vector3d box_min_W{-0.3, 2.0, 0.0};              ///< box corner, min x y z [m]
  Eigen::Vector3d box_max_W{0.3, 2.6, 0.6};               ///< box corner, max x y z [m]
  double light = 0.0;       ///< 0 = total darkness, 1 = full texture contrast
  double texture_cell_m = 0.06;  ///< size of the texture's texture cells [m]

  std::vector<Eigen::Vector3d> BoxCorners_W() const {
    std::vector<Eigen::Vector3d> corners;
    for (int i = 0; i < 8; ++i) {
      corners.emplace_back(i & 1 ? box_max_W.x() : box_min_W.x(),
                           i & 2 ? box_max_W.y() : box_min_W.y(),
                           i & 4 ? box_max_W.z() : box_min_W.z());
    }
    return corners;
  }
};

/// Camera at p_WC looking along world direction `forward` (not vertical), rolled by `roll_rad`
/// about its optical axis. Returns X_WC (C: x right, y down, z forward).
inline Eigen::Isometry3d LookPose(const Eigen::Vector3d& p_WC, const Eigen::Vector3d& forward,
                                  double roll_rad = 0.0) {
  const Eigen::Vector3d z = forward.normalized();
  const Eigen::Vector3d x0 = z.cross(Eigen::Vector3d::UnitZ()).normalized();  // right
  const Eigen::Vector3d y0 = z.cross(x0);                                       // down
  Eigen::Matrix3d R_WC;
  R_WC << x0, y0, z;
  R_WC = R_WC * Eigen::AngleAxisd(roll_rad, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  Eigen::Isometry3d X_WC = Eigen::Isometry3d::Identity();
  X_WC.linear() = R_WC;
  X_WC.translation() = p_WC;
  return X_WC;
}

namespace internal {

inline double LatticeValue(std::int64_t i, std::int64_t j, std::int64_t k) {
  std::uint64_t h = static_cast<std::uint64_t>(i) * 0x9E3779B97F4A7C15ULL ^
                    static_cast<std::uint64_t>(j) * 0xC2B2AE3D27D4EB4FULL ^
                    static_cast<std::uint64_t>(k) * 0x165667B19E3779F9ULL;
  h ^= h >> 29;
  h *= 0xBF58476D1CE4E5B9ULL;
  h ^= h >> 32;
  return static_cast<double>(h >> 11) * 0x1.0p-53;
}

// Blocky random texture in [0, 1] at world point p: one random grey per cubic cell, so cell
// corners are sharp image corners.
inline double Texture(const Eigen::Vector3d& p, double cell) {
  const Eigen::Vector3d f = (p / cell).array().floor();
  return LatticeValue(static_cast<std::int64_t>(f.x()), static_cast<std::int64_t>(f.y()),
                      static_cast<std::int64_t>(f.z()));
}

// Ray parameter of the entry into an axis-aligned box, or +inf.
inline double HitBox(const Eigen::Vector3d& o, const Eigen::Vector3d& d, const Eigen::Vector3d& lo,
                     const Eigen::Vector3d& hi) {
  double t0 = 0.0, t1 = std::numeric_limits<double>::infinity();
  for (int a = 0; a < 3; ++a) {
    if (std::fabs(d[a]) < 1e-12) {
      if (o[a] < lo[a] || o[a] > hi[a]) return std::numeric_limits<double>::infinity();
      continue;
    }
    double ta = (lo[a] - o[a]) / d[a], tb = (hi[a] - o[a]) / d[a];
    if (ta > tb) std::swap(ta, tb);
    t0 = std::max(t0, ta);
    t1 = std::min(t1, tb);
  }
  return t0 <= t1 && t0 > 0.0 ? t0 : std::numeric_limits<double>::infinity();
}

}  // namespace internal

inline RgbdFrame RenderSynthetic(const SyntheticWorld& world, const Eigen::Isometry3d& X_WC,
                                 const CameraIntrinsics& K = CameraIntrinsics{}) {
  RgbdFrame frame;
  frame.intrinsics = K;
  frame.depth = cv::Mat::zeros(K.height_px, K.width_px, CV_32FC1);
  frame.color = cv::Mat::zeros(K.height_px, K.width_px, CV_8UC3);
  const Eigen::Matrix3d R = X_WC.linear();
  const Eigen::Vector3d o = X_WC.translation();
  constexpr double kInf = std::numeric_limits<double>::infinity();
  for (int v = 0; v < K.height_px; ++v) {
    for (int u = 0; u < K.width_px; ++u) {
      // Ray with unit optical-axis component, so the ray parameter is the planar depth.
      const Eigen::Vector3d d = R * Eigen::Vector3d((u - K.cx) / K.fx, (v - K.cy) / K.fy, 1.0);
      double t = kInf;
      if (d.z() < 0.0) t = std::min(t, -o.z() / d.z());
      if (d.y() > 0.0) t = std::min(t, (world.wall_y_m - o.y()) / d.y());
      t = std::min(t, internal::HitBox(o, d, world.box_min_W, world.box_max_W));
      if (!(t < kInf)) continue;
      frame.depth.at<float>(v, u) = static_cast<float>(t);
      const double grey = world.light * 255.0 * internal::Texture(o + t * d, world.texture_cell_m);
      const auto g = static_cast<std::uint8_t>(std::clamp(std::lround(grey), 0L, 255L));
      frame.color.at<cv::Vec3b>(v, u) = cv::Vec3b(g, g, g);
    }
  }
  return frame;
}

}  // namespace dve::testing
