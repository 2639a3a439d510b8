#pragma once

#include <Eigen/Geometry>
#include <optional>
#include <string>
#include <vector>

#include "estimator/core/measurements.h"
#include "estimator/features/feature.h"
#include "estimator/features/matching.h"

/// Scoring a feature front end on pairs of rendered frames with known poses: where a pixel of
/// one frame truly lands in the other (from its rendered depth and the two camera poses),
/// repeatability of the keypoints, and precision / recall of descriptor matching.
namespace dve {

/// One rendered frame with its true camera pose.
struct PosedFrame {
  const RgbdFrame* frame = nullptr;
  Eigen::Isometry3d X_WC = Eigen::Isometry3d::Identity();  ///< optical frame C in W
};

/// Where pixel uv_a of `a` truly appears in `b` [px]: back-projected with a's depth at the
/// (rounded) pixel, moved by the true poses and projected into b. nullopt when a has no depth
/// there, the point is behind b or outside b's image, or b sees a nearer surface there (the
/// point is occluded: b's depth is more than occlusion_tolerance (relative) in front of it).
std::optional<Eigen::Vector2d> TransferPixel(const PosedFrame& a, const PosedFrame& b,
                                             const Eigen::Vector2d& uv_a,
                                             double occlusion_tolerance = 0.03);

struct PairScore {
  int features_a = 0;    ///< keypoints in the first frame
  int features_b = 0;    ///< keypoints in the second frame
  int transferable = 0;  ///< first-frame keypoints visible in the second frame
  int repeated = 0;      ///< of those, with a second-frame keypoint within tolerance_px
  int matches = 0;       ///< accepted descriptor matches
  int correct = 0;       ///< matches whose second-frame keypoint is within tolerance_px of truth
};

/// Scores one pair: repeatability = repeated / transferable, precision = correct / matches,
/// recall = correct / repeated (a correct match needs a repeated keypoint).
PairScore ScorePair(const PosedFrame& a, const PosedFrame& b, const FeatureList& features_a,
                    const FeatureList& features_b, const DescriptorMatchConfig& match,
                    double tolerance_px);

/// Sums of several pair scores and the ratios over the sums (0 when the denominator is 0).
struct ScoreTotals {
  PairScore sum;
  int pairs = 0;
  void Add(const PairScore& s);
  double Repeatability() const;
  double Precision() const;
  double Recall() const;
};

/// The in-plane orientation of the image of a camera at pose X_WC that points along W's
/// gravity (-z of W) [rad, image axes: x right, y down]; 0 when C looks straight up or down.
/// Descriptors oriented by it in every frame rotate exactly with the true camera roll, so a
/// descriptor can be judged apart from the estimate of its orientation.
double TrueGravityAngle(const Eigen::Isometry3d& X_WC);

/// OpenCV ORB (nfeatures keypoints, detectAndCompute) as Features: ORB's 256-bit string in the
/// Descriptor256 layout (bit i = bit i % 8 of byte i / 8), modality visual, depth from the frame.
FeatureList OrbFeatures(const RgbdFrame& frame, int nfeatures);

}  // namespace dve
