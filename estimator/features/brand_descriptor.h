#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <cstdint>
#include <limits>
#include <opencv2/core/mat.hpp>
#include <unordered_map>
#include <vector>

#include "estimator/core/measurements.h"
#include "estimator/features/brand_pattern.h"
#include "estimator/features/feature.h"
#include "estimator/features/features_config.h"

/// The BRAND descriptor (Nascimento et al., IROS 2012) with the visual test of the paper's
/// eq. 4. For each of the 256 pattern pairs (p1, p2), rotated by the keypoint orientation and
/// scaled by the keypoint depth:
///  - visual bit (eq. 4): max(0, mean9x9(p1) - I_DN) < max(0, mean9x9(p2) - I_DN); with
///    visual_test "pixel" the comparison I(p1) < I(p2) as the paper writes eq. 3, with
///    "patch_mean" eq. 3 on the 9x9 means (box sums, as BRAND smooths before its tests), so
///    that eq. 4's I_DN clip can be judged on its own;
///  - depth bit (BRAND): n1 . n2 <= cos(45 deg) and (P1 - P2) . (n1 - n2) < 0, with P the 3D
///    points in C and n unit normals pointing toward the camera; 0 wherever depth or a normal is
///    missing;
///  - descriptor = visual OR depth.
/// In the dark both means clip to 0, every visual bit is 0, and the descriptor degrades to the
/// depth bits alone.
///
/// Orientation: BRAND took SURF's; here the keypoint angle is the direction of the sum of two
/// centroid offsets over a disc of radius orientation_radius_px * scale:
///  - the intensity centroid (Rosin; ORB's), weights max(0, I - I_DN);
///  - the depth-offset centroid: sum of clip(z - z_keypoint, +-orientation_max_depth_offset_m)
///    times the pixel offset, divided by (pixel count * orientation_max_depth_offset_m), times
///    orientation_depth_weight. Measured against the clip rather than normalised by its own
///    mass, it is large at real depth structure and vanishes on flat surfaces, where it would
///    otherwise turn the depth ripple of a fronto-parallel wall into a random direction.
/// Both offsets rotate with the image, so their sum does too. On a black image the intensity
/// term is exactly 0 and the depth term alone orients the pattern (at a depth corner it points
/// to the background); with neither (flat and black) the angle is 0.
namespace dve {

struct BrandResult {
  Descriptor256 descriptor;   ///< visual OR depth
  Descriptor256 visual_bits;  ///< the visual string alone
  Descriptor256 depth_bits;   ///< the geometric string alone
  double angle_rad = 0.0;     ///< orientation, image axes (x right, y down) [rad]
  double scale = 1.0;         ///< pattern scale from the keypoint depth
  double depth_m = 0.0;       ///< depth at the keypoint [m], 0 = none
};

class BrandExtractor {
 public:
  explicit BrandExtractor(const BrandConfig& config,
                          const BrandPattern& pattern = StoredBrandPattern());

  /// Prepares one frame: `gray` CV_8UC1 and `depth` CV_32FC1 [m] registered to it.
  void SetFrame(const cv::Mat& gray, const cv::Mat& depth, const CameraIntrinsics& intrinsics);

  /// Descriptor at pixel `uv_px` (rounded to the nearest pixel). Sample points outside the image
  /// are clamped to its border. Describing fills a per-frame cache of each sampled pixel's patch
  /// mean and normal, so one extractor must not describe from two threads at once.
  BrandResult Describe(const Eigen::Vector2d& uv_px) const;
  /// The same with a given orientation instead of the measured one: guided matching describes
  /// the candidates of a tracked feature with the feature's own angle, which changes little
  /// between frames while a dark image makes the measured angle noisy. Kept for the rest of
  /// the frame: the consensus pass and the update that follows it search a feature's
  /// candidates twice, and about a third of a frame's describes repeat one.
  BrandResult DescribeOriented(const Eigen::Vector2d& uv_px, double angle_rad) const;

  /// The frame's registered depth [m], 0 where missing.
  const cv::Mat& depth() const { return depth_; }

 private:
  /// What the tests need of one sample point, half a cache line per pixel of the sample cache
  /// (the point is recomputed from the pixel and the depth).
  struct alignas(32) Sample {
    Eigen::Vector3d normal = Eigen::Vector3d::Zero();  ///< unit normal toward the camera
    float depth_m = 0.0f;  ///< smoothed depth [m]; 0 where the pixel has no normal
    /// The eq. 4 patch mean minus I_DN (or the pixel, eq. 3) [DN]. Float orders the samples
    /// exactly as double does: two different means of patches of at most 15 x 15 pixels differ
    /// by at least 1 / 225^2 DN, more than a float's spacing below 256 (2^-16), so rounding
    /// never merges or swaps them.
    float intensity = 0.0f;
  };

  /// Computes the cache entry of pixel (u, v), row-major index `index`, unless this frame
  /// already has: samples are computed on their first use in a frame, as guided matching
  /// describes many candidates a pixel or two apart, whose patterns land on the same pixels.
  void ComputeSample(std::size_t index, int u, int v) const;
  double PatchIntensity(int u, int v) const;
  bool PointAndNormal(int u, int v, Eigen::Vector3d& point, Eigen::Vector3d& normal) const;
  double Orientation(int u, int v, double scale, double keypoint_depth_m) const;
  /// Both strings from the samples at pixels (u[i], v[i]) of cache index pixel[i] (pair i
  /// uses samples 2i and 2i + 1).
  void PairTests(const std::uint32_t* pixel, const int* u, const int* v, BrandResult& out) const;
  /// The pattern's 512 sample offsets [px] (sample 2i and 2i + 1 are pair i's), rotated by
  /// c = cos(angle) scale, s = sin(angle) scale and rounded.
  struct SampleOffsetTable {
    std::array<int, 2 * kBrandPairCount> du, dv;
  };
  /// Kept for the next call, as guided matching describes all candidates of a feature with one
  /// angle and, nearer than 2 m, one scale.
  const SampleOffsetTable& SampleOffsets(double c, double s) const;
  /// The pixel `uv_px` rounds to, clamped to the image.
  cv::Point NearestPixel(const Eigen::Vector2d& uv_px) const;
  /// Describe and DescribeOriented at a pixel of NearestPixel: `angle_rad` null measures the
  /// orientation.
  BrandResult DescribeAt(cv::Point pixel, const double* angle_rad) const;

  BrandConfig config_;
  BrandPattern pattern_;
  double cos_normal_angle_ = 0.0;
  bool patch_test_ = true;     ///< 9x9 means rather than single pixels
  double dark_noise_dn_ = 0.0; ///< subtracted from the means: I_DN for eq. 4, else 0
  /// 1 / n for each patch area n (clipped at the border): a patch mean is its sum times this.
  /// Multiplying instead of dividing moves a mean by a double's ulp at most, far less than
  /// two different means differ (Sample::intensity), so no comparison changes.
  std::vector<double> inverse_area_;
  cv::Mat gray_;
  cv::Mat depth_;
  cv::Mat integral_;        ///< CV_32SC1, (rows+1) x (cols+1)
  cv::Mat smooth_depth_;    ///< box-smoothed depth [m], 0 where the box saw an invalid pixel
  CameraIntrinsics intrinsics_;
  /// Normalised ray coordinates (u - cx) / fx of each column and (v - cy) / fy of each row,
  /// tabulated once per frame: the normals need them at 5 pixels of each of 512 samples.
  std::vector<double> ray_x_, ray_y_;
  /// The sample cache, row-major over the frame: an entry is valid where its stamp equals the
  /// frame's (SetFrame moves the frame stamp on instead of clearing the cache). The stamps are
  /// a byte each, 64 pixels to a cache line, as every lookup reads one.
  mutable std::vector<Sample> sample_cache_;
  mutable std::vector<std::uint8_t> sample_stamp_;
  std::uint8_t frame_stamp_ = 0;
  /// DescribeOriented's results of this frame, by pixel index and the angle's bits.
  struct OrientedKey {
    std::uint32_t pixel;
    std::uint64_t angle_bits;
    bool operator==(const OrientedKey& o) const {
      return pixel == o.pixel && angle_bits == o.angle_bits;
    }
  };
  struct OrientedKeyHash {
    std::size_t operator()(const OrientedKey& k) const {
      return std::hash<std::uint64_t>()(k.angle_bits * 0x9E3779B97F4A7C15ull ^ k.pixel);
    }
  };
  mutable std::unordered_map<OrientedKey, BrandResult, OrientedKeyHash> oriented_;
  /// The pattern's sample points as doubles, in SampleOffsetTable's order.
  std::array<double, 2 * kBrandPairCount> pattern_x_{}, pattern_y_{};
  /// SampleOffsets' last result and the c, s it was rotated with.
  mutable SampleOffsetTable sample_offsets_{};
  mutable double offsets_c_ = std::numeric_limits<double>::quiet_NaN(), offsets_s_ = 0.0;
};

}  // namespace dve
