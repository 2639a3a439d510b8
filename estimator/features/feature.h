#pragma once

#include <Eigen/Core>
#include <array>
#include <bitset>
#include <cstdint>
#include <vector>

/// The front end's output and the filter's input: one selected keypoint of an RGB-D frame with
/// its descriptor. Shared by estimator/features (which makes them) and estimator/filter (which
/// tracks them), so neither depends on the other's internals.
///
/// Frames: pixel coordinates in the colour image of C [px], pixel centres at integers.
namespace dve {

/// Which score map selected a keypoint (paper, eq. 2): the visual map V_s, the depth map D_s, or
/// both (each contributed a non-zero score at the pixel).
enum class FeatureModality : std::uint8_t { kVisual, kDepth, kMultimodal };

/// A 256-bit binary descriptor (BRAND layout: bit i compares the i-th pair of the pattern).
using Descriptor256 = std::bitset<256>;

/// Hamming distance between two descriptors, 0 to 256.
inline int HammingDistance(const Descriptor256& a, const Descriptor256& b) {
  return static_cast<int>((a ^ b).count());
}

/// The local depth shape around a keypoint: kDepthTemplateSide^2 samples, MatchConfig's
/// template_step_px apart, of the front end's depth (dropouts filled when
/// DepthScoreConfig::fill_holes is on) minus the keypoint's, clipped to
/// +-template_clip_m [m]; NaN where depth is missing. Guided matching tracks with it the depth
/// features whose descriptor has too few bits set (flat, dark surroundings).
inline constexpr int kDepthTemplateSide = 9;
using DepthTemplate = std::array<float, kDepthTemplateSide * kDepthTemplateSide>;

struct Feature {
  Eigen::Vector2d uv_px = Eigen::Vector2d::Zero();  ///< keypoint position [px]
  double score = 0.0;                 ///< combined score C_s at the keypoint, in [0, s_sat]
  FeatureModality modality = FeatureModality::kVisual;
  double depth_m = 0.0;               ///< registered depth at the keypoint [m]; 0 = none
  /// How far the depth behind it reaches at an occluding edge [m]; 0 off edges, and always 0
  /// with features.depth.keypoint_depth "pixel" (keypoint_depth.h).
  double depth_edge_step_m = 0.0;
  Descriptor256 descriptor;           ///< modified BRAND descriptor
  double angle_rad = 0.0;             ///< the descriptor's orientation, image axes [rad]
  DepthTemplate depth_template{};     ///< depth shape around the keypoint (see above) [m]
  /// How far nearly-as-good candidates of a guided match spread around uv_px: their weighted
  /// second moment [px^2] (MatchConfig::spread_margin_sigma). Along an edge the shape repeats,
  /// so the match says little there; the filter adds this to the pixel noise. 0 otherwise.
  Eigen::Matrix2d match_spread_px2 = Eigen::Matrix2d::Zero();
};

using FeatureList = std::vector<Feature>;

}  // namespace dve
