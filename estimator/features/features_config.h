#pragma once

#include <string>

#include "estimator/core/config.h"
#include "estimator/core/stereo_depth.h"

/// Parameters of the multimodal front end (paper, "Feature Detection" and "Descriptor
/// Extraction"). The paper gives the structure but not the values of lambda, gamma, s_sat and
/// I_DN; the defaults below are this project's choices, each with its reason.
namespace dve {

/// Visual score map V_s: ORB (FAST corners on an image pyramid, Harris-scored) gated by the
/// minimum Harris score lambda.
struct VisualScoreConfig {
  int max_keypoints = 500;       ///< ORB nfeatures: most keypoints ORB keeps before the gate
  /// ORB nlevels. 1 by default: each further level costs about as much as the whole rest of the
  /// front end (`dve bench features`), and the filter matches consecutive frames 0.1 s apart,
  /// where scale changes little. Raise it for scale invariance.
  int pyramid_levels = 1;
  double pyramid_scale = 1.2;    ///< ORB scaleFactor between levels
  int fast_threshold = 10;       ///< FAST intensity threshold [DN]; low so dark images still fire
  int orb_edge_threshold = 31;   ///< ORB border without keypoints [px]
  /// lambda: minimum Harris score (OpenCV ORB's normalised Harris response, k = 0.04, 7x7).
  /// 1e-6 rejects the isolated noise corners of a dark frame (measured on dark renders, README).
  double min_harris_score = 1e-6;

  template <class Archive>
  void Serialize(Archive& a) {
    a.Field("max_keypoints", max_keypoints);
    a.Field("pyramid_levels", pyramid_levels);
    a.Field("pyramid_scale", pyramid_scale);
    a.Field("fast_threshold", fast_threshold);
    a.Field("orb_edge_threshold", orb_edge_threshold);
    a.Field("min_harris_score", min_harris_score);
  }
  void Validate() const;
};

/// Depth score map D_s (eq. 1): Laplacian of the registered depth minus the summed D435 depth
/// errors e(z) = z^2 * subpixel / (focal * baseline) of the neighbours used, clipped at 0, then
/// non-maximum suppression and the 30-60 degree gradient-direction test. The dropout filling
/// before it is an addition to the paper (depth_hole_fill.h); it applies to every use of the
/// depth image in the front end.
struct DepthScoreConfig {
  /// Fill a dropout with the median of its valid neighbours. Without it the D435 model's
  /// dropouts at occluding edges remove most depth corners beyond 2 m, and the dark flight
  /// meets its criteria on 7 of seeds 1-20 instead of 17 (README "Estimator settings,
  /// measured"); false is the paper's front end.
  bool fill_holes = true;
  int fill_min_neighbours = 3;      ///< a dropout is filled with at least this many valid of 8
  int laplacian_neighbours = 4;     ///< 4 (cross) or 8 (3x3) neighbours in the Laplacian
  double stereo_focal_px = 384.2;   ///< focal length of the D435 depth imager (640x480) [px]
  double stereo_baseline_m = 0.05;  ///< D435 stereo baseline [m]
  double stereo_subpixel_px = 0.08; ///< RMS disparity error [px] (Intel's recommended figure)
  int nms_radius_px = 2;            ///< a keypoint is the maximum of its (2r+1)^2 window
  double min_gradient_angle_deg = 30.0;  ///< gradient direction folded into [0, 90] deg ...
  double max_gradient_angle_deg = 60.0;  ///< ... must lie in [min, max]: corners, not edges
  /// The depth a keypoint and its matches get (keypoint_depth.h), also the reference of its
  /// depth template: "pixel", the registered depth at its pixel, or where that is missing the
  /// template's first valid neighbour (the paper's reading); "foreground", the median of the
  /// nearest cluster in a (2 keypoint_depth_radius_px + 1)^2 window, with the edge step behind it
  /// (the default: measured better, README "Estimator settings, measured").
  std::string keypoint_depth = "foreground";
  int keypoint_depth_radius_px = 2;

  template <class Archive>
  void Serialize(Archive& a) {
    a.Field("fill_holes", fill_holes);
    a.Field("fill_min_neighbours", fill_min_neighbours);
    a.Field("laplacian_neighbours", laplacian_neighbours);
    a.Field("stereo_focal_px", stereo_focal_px);
    a.Field("stereo_baseline_m", stereo_baseline_m);
    a.Field("stereo_subpixel_px", stereo_subpixel_px);
    a.Field("nms_radius_px", nms_radius_px);
    a.Field("min_gradient_angle_deg", min_gradient_angle_deg);
    a.Field("max_gradient_angle_deg", max_gradient_angle_deg);
    a.Field("keypoint_depth", keypoint_depth);
    a.Field("keypoint_depth_radius_px", keypoint_depth_radius_px);
  }
  void Validate() const;

  /// The stereo pair these keys describe (filled from sensors.depth unless a scenario sets them).
  StereoDepthSpec stereo() const { return {stereo_focal_px, stereo_baseline_m, stereo_subpixel_px}; }
  /// D435 RMS depth error at depth z [m], in metres.
  double DepthError(double z_m) const { return stereo().DepthSigma(z_m); }
};

/// Combined map (eq. 2) C_s = min(gamma V_s + (1 - gamma) D_s, s_sat) and the selection of the
/// best keypoints under an adaptive minimum spacing.
struct SelectionConfig {
  double gamma = 0.5;          ///< weight of the visual map (1 visual only, 0 depth only)
  /// s_sat: saturation of C_s. At 0.5 (with gamma 0.5) a multimodal point can score no more
  /// than the best point of a single modality, so the best of each modality survive next to
  /// the multimodal ones (paper: "maintain the best keypoints from each modality").
  double s_sat = 0.5;
  int target_count = 100;      ///< number of keypoints the spacing adapts toward
  /// The spacing adapts until the spaced set holds oversampling * target_count points, of which
  /// the best target_count are kept. Packing exactly target_count points makes the choice
  /// fragile (a small score change re-packs the whole image); slack keeps it score-led.
  double oversampling = 2.0;
  double min_spacing_px = 4.0;   ///< smallest allowed distance between keypoints [px]
  double max_spacing_px = 80.0;  ///< largest distance tried [px]
  int border_px = 32;          ///< no keypoint closer to the image border [px] (descriptor support)

  template <class Archive>
  void Serialize(Archive& a) {
    a.Field("gamma", gamma);
    a.Field("s_sat", s_sat);
    a.Field("target_count", target_count);
    a.Field("oversampling", oversampling);
    a.Field("min_spacing_px", min_spacing_px);
    a.Field("max_spacing_px", max_spacing_px);
    a.Field("border_px", border_px);
  }
  void Validate() const;
};

/// The BRAND descriptor with the paper's modified visual test (eq. 4).
struct BrandConfig {
  /// "patch_mean_dark_noise": eq. 4, 9x9 means minus I_DN clipped at 0 (the paper's);
  /// "pixel": eq. 3, the direct intensity comparison of original BRAND as the paper states it;
  /// "patch_mean": eq. 3 on the 9x9 means (BRAND smooths the image before its tests).
  std::string visual_test = "patch_mean_dark_noise";
  int patch_half_size_px = 4;         ///< 4 gives the paper's 9x9 patches; at most 7
  double dark_noise_intensity = 3.0;  ///< I_DN [DN, 8 bit]; measure it on dark frames (README)
  double normal_angle_deg = 45.0;     ///< depth bit needs n1 . n2 <= cos(this)
  int depth_smoothing_half_size_px = 2;  ///< box smoothing of depth before normals [px]
  int normal_step_px = 3;             ///< normals from central differences over +-step [px]
  /// Pattern scale from the keypoint depth d [m] (BRAND):
  /// s = max(scale_min, (scale_offset - scale_slope_per_m * max(scale_depth_floor_m, d)) / scale_divisor).
  double scale_min = 0.2;
  double scale_offset = 3.8;
  double scale_slope_per_m = 0.4;
  double scale_depth_floor_m = 2.0;
  double scale_divisor = 3.0;
  /// Orientation (see brand_descriptor.h): radius of the disc over which the intensity centroid
  /// and the depth-offset centroid are taken [px], and the weight of the depth one.
  int orientation_radius_px = 15;
  double orientation_depth_weight = 1.0;
  double orientation_max_depth_offset_m = 0.5;  ///< depth offsets are clipped to +- this [m]

  template <class Archive>
  void Serialize(Archive& a) {
    a.Field("visual_test", visual_test);
    a.Field("patch_half_size_px", patch_half_size_px);
    a.Field("dark_noise_intensity", dark_noise_intensity);
    a.Field("normal_angle_deg", normal_angle_deg);
    a.Field("depth_smoothing_half_size_px", depth_smoothing_half_size_px);
    a.Field("normal_step_px", normal_step_px);
    a.Field("scale_min", scale_min);
    a.Field("scale_offset", scale_offset);
    a.Field("scale_slope_per_m", scale_slope_per_m);
    a.Field("scale_depth_floor_m", scale_depth_floor_m);
    a.Field("scale_divisor", scale_divisor);
    a.Field("orientation_radius_px", orientation_radius_px);
    a.Field("orientation_depth_weight", orientation_depth_weight);
    a.Field("orientation_max_depth_offset_m", orientation_max_depth_offset_m);
  }
  void Validate() const;

  /// Pattern scale at keypoint depth d [m]; d <= 0 (no depth) counts as near (scale 1 branch).
  double PatternScale(double depth_m) const;
};

/// Guided matching of tracked features (feature_search.h). Matching two detected sets
/// (MatchFeatures, `dve eval-features`) has its own settings (DescriptorMatchConfig).
struct MatchConfig {
  /// Guided matching (feature_search.h) describes the window's pixels on a grid of this step,
  /// then the 1-px neighbours of the best one [px]. 1 describes every pixel.
  int search_grid_step_px = 2;
  /// A descriptor search whose window reaches farther than this from its centre [px] (along u
  /// or v) describes it first at twice the step, then the step grid around the best pixel and
  /// around the best one farther than search_exclusion_px from it (the ratio test's runner-up),
  /// then the 1-px neighbours: about half the describes of a wide window. Hand-held motion gives
  /// windows that reach up to 20 px along u; most of a flight's reach 4 px and keep the whole
  /// step grid (README "Guided matching"). search_max_radius_px or more: never.
  int search_coarse_beyond_px = 8;
  /// A guided match must beat every grid pixel farther than search_exclusion_px from it by this
  /// ratio of distances (best < ratio * runner-up); 1 turns the test off.
  double search_ratio = 0.8;
  double search_exclusion_px = 3.0;
  int search_min_bits = 16;  ///< a query descriptor needs this many bits set to be searched
  /// Below search_min_bits the depth template (feature.h) is searched instead: mean absolute
  /// difference over the samples valid in both, at most template_max_cost_m, with at least
  /// template_min_valid_fraction of the samples valid; the same ratio test.
  int template_step_px = 2;            ///< spacing of the template samples [px]
  double template_clip_m = 0.25;       ///< relative depths are clipped to +- this [m]
  double template_max_cost_m = 0.03;   ///< largest accepted mean absolute difference [m] ...
  /// ... plus this many times the D435's sigma_z at the match's depth: two noisy templates
  /// differ by about 1.1 sigma_z even at the right pixel, so a fixed limit loses every depth
  /// feature beyond about 2 m. The spread (or the ratio test) still handles an ambiguous match.
  /// 1.5, measured with fill_holes for every estimator scenario (README).
  double template_noise_factor = 1.5;
  double template_min_valid_fraction = 0.6;
  /// A depth-shape match's spread (Feature::match_spread_px2): the window's candidates weighted
  /// by exp(-(cost - best)^2 / (2 margin^2)) with margin this times the D435's sigma_z at the
  /// match, in place of the ratio test, so a slide along an edge only weakens the update
  /// along it. 0: no spread, the ratio test as in the paper's search. 0.15 measured best of
  /// 0.05, 0.15 and 0.3 (README "Estimator settings, measured").
  double spread_margin_sigma = 0.15;

  template <class Archive>
  void Serialize(Archive& a) {
    a.Field("search_grid_step_px", search_grid_step_px);
    a.Field("search_coarse_beyond_px", search_coarse_beyond_px);
    a.Field("search_ratio", search_ratio);
    a.Field("search_exclusion_px", search_exclusion_px);
    a.Field("search_min_bits", search_min_bits);
    a.Field("template_step_px", template_step_px);
    a.Field("template_clip_m", template_clip_m);
    a.Field("template_max_cost_m", template_max_cost_m);
    a.Field("template_noise_factor", template_noise_factor);
    a.Field("template_min_valid_fraction", template_min_valid_fraction);
    a.Field("spread_margin_sigma", spread_margin_sigma);
  }
  void Validate() const;
};

struct FeaturesConfig {
  VisualScoreConfig visual;
  DepthScoreConfig depth;
  SelectionConfig selection;
  BrandConfig brand;
  MatchConfig match;

  template <class Archive>
  void Serialize(Archive& a) {
    a.Field("visual", visual);
    a.Field("depth", depth);
    a.Field("selection", selection);
    a.Field("brand", brand);
    a.Field("match", match);
  }
  void Validate() const;
};

}  // namespace dve
