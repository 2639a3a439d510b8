#pragma once

#include <Eigen/Core>

#include "estimator/core/config.h"
#include "estimator/core/stereo_depth.h"
#include "estimator/features/feature.h"

/// Configuration of the robot-centric EKF (estimator/filter). Plain structs with defaults,
/// Serialize and Validate (estimator/core/config.h); the YAML archives of sim/scenario read
/// them, nothing here depends on yaml-cpp.
namespace dve {

/// IMU noise in the Kalibr continuous-time model, per axis, the same keys and units as the
/// simulator's ImuConfig (sim/scenario/imu_config.h). Defaults: the VN-100 figures used there.
struct FilterImuNoiseConfig {
  double gyro_noise_density = 6.11e-5;     ///< sigma_g [rad/s/sqrt(Hz)]
  double gyro_bias_random_walk = 4.0e-6;   ///< sigma_bg [rad/s^2/sqrt(Hz)]
  double accel_noise_density = 1.37e-3;    ///< sigma_a [m/s^2/sqrt(Hz)]
  double accel_bias_random_walk = 5.0e-5;  ///< sigma_ba [m/s^3/sqrt(Hz)]

  template <class Archive>
  void Serialize(Archive& a) {
    a.Field("gyro_noise_density", gyro_noise_density);
    a.Field("gyro_bias_random_walk", gyro_bias_random_walk);
    a.Field("accel_noise_density", accel_noise_density);
    a.Field("accel_bias_random_walk", accel_bias_random_walk);
  }
  void Validate() const;
};

/// Rigid mounting of the colour camera C and of the body frame B relative to the IMU frame I.
/// Rotations as roll, pitch, yaw in degrees (R = Rz(yaw) Ry(pitch) Rx(roll), so3.h).
struct FilterExtrinsicsConfig {
  /// Position of C in I [m].
  Eigen::Vector3d p_IC_m = Eigen::Vector3d::Zero();
  /// Orientation R_IC [deg]. The default looks along I's x axis: C's z = I's x, C's x = -I's y,
  /// C's y = -I's z (a forward-looking camera on a body with x forward, z up).
  Eigen::Vector3d rpy_IC_deg = Eigen::Vector3d(-90.0, 0.0, -90.0);
  /// Position of B in I [m]; the estimate is reported for B.
  Eigen::Vector3d p_IB_m = Eigen::Vector3d::Zero();
  /// Orientation R_IB [deg].
  Eigen::Vector3d rpy_IB_deg = Eigen::Vector3d::Zero();

  template <class Archive>
  void Serialize(Archive& a) {
    a.Field("p_IC_m", p_IC_m);
    a.Field("rpy_IC_deg", rpy_IC_deg);
    a.Field("p_IB_m", p_IB_m);
    a.Field("rpy_IB_deg", rpy_IB_deg);
  }
  void Validate() const;
};

/// Landmarks in the state and how they are matched and initialised.
struct FilterFeatureConfig {
  int max_features = 25;               ///< feature slots in the state (ROVIO's default)
  double pixel_noise_px = 1.0;         ///< reprojection noise sigma per axis [px] ...
  /// ... of features of the visual and multimodal modality, and this one of depth features
  /// (tracked by their depth shape with track_depth_by_shape) [px].
  double depth_pixel_noise_px = 1.0;
  /// Search window: detections within this many sigmas of the predicted pixel (Mahalanobis
  /// distance in the predicted pixel covariance) ...
  double search_sigma = 4.0;
  double search_min_radius_px = 3.0;   ///< ... but at least this radius [px]
  double search_max_radius_px = 80.0;  ///< ... and at most this radius [px]
  int max_hamming_distance = 80;       ///< a match needs at most this many differing bits of 256
  double gate_chi2 = 9.21;             ///< innovation gate: chi-square, 2 DoF, 99 %
  /// Huber weighting of pixel updates: an innovation beyond this many sigmas (Mahalanobis)
  /// inflates the pixel variance by its excess, sqrt(chi2) / huber_sigma; 0 disables.
  double huber_sigma = 2.0;
  int max_misses = 3;                  ///< frames in a row without a used match before a drop
  /// A depth feature is dropped after this many frames (0: never), and a fresh detection, with
  /// a fresh template and depth, takes its place. Its depth-shape matches are noisy (the D435's
  /// sigma_z is 10 cm at 5 m) and each is searched about the prediction, so an old track wanders
  /// off its point: 3 % of feature-frames were more than 3 px off in a track's first 10 frames,
  /// 37 % at 30-69 (README "Track audit").
  int max_depth_feature_age_frames = 15;
  double min_spacing_px = 15.0;        ///< a new feature keeps this distance to tracked ones [px]
  double image_margin_px = 2.0;        ///< predicted pixels this close to the border are lost
  /// Guided matching tracks features the depth map selected by their depth shape instead of the
  /// descriptor (feature_search.h).
  bool track_depth_by_shape = true;
  /// Match every frame against the descriptor (and depth shape) of the feature's first
  /// observation rather than the last match's: the reference then cannot creep along an edge
  /// by a pixel per frame.
  bool keep_first_descriptor = true;
  /// One-point consensus (Civera et al. 2010) with guided matching: every slot is searched from
  /// the prior, each match is tried alone as an update, and the one that brings most other
  /// matches within this chi-square (2 DoF, under their pixel noise) wins. Its agreeing matches
  /// update first; every other slot is searched again on the updated state and gated as usual.
  /// 0 disables (the paper's sequential search and update); the default is the gate's 99 %.
  double consensus_chi2 = 9.21;
  double bearing_random_walk = 0.0;    ///< extra bearing process noise [rad/sqrt(s)]
  double inverse_depth_random_walk = 0.0;  ///< extra inverse-depth process noise [1/m/sqrt(s)]

  template <class Archive>
  void Serialize(Archive& a) {
    a.Field("max_features", max_features);
    a.Field("pixel_noise_px", pixel_noise_px);
    a.Field("depth_pixel_noise_px", depth_pixel_noise_px);
    a.Field("track_depth_by_shape", track_depth_by_shape);
    a.Field("keep_first_descriptor", keep_first_descriptor);
    a.Field("search_sigma", search_sigma);
    a.Field("search_min_radius_px", search_min_radius_px);
    a.Field("search_max_radius_px", search_max_radius_px);
    a.Field("max_hamming_distance", max_hamming_distance);
    a.Field("gate_chi2", gate_chi2);
    a.Field("huber_sigma", huber_sigma);
    a.Field("consensus_chi2", consensus_chi2);
    a.Field("max_misses", max_misses);
    a.Field("max_depth_feature_age_frames", max_depth_feature_age_frames);
    a.Field("min_spacing_px", min_spacing_px);
    a.Field("image_margin_px", image_margin_px);
    a.Field("bearing_random_walk", bearing_random_walk);
    a.Field("inverse_depth_random_walk", inverse_depth_random_walk);
  }
  void Validate() const;

  /// Pixel noise variance of a feature of modality `m` [px^2].
  double PixelVariance(FeatureModality m) const {
    const double sigma = m == FeatureModality::kDepth ? depth_pixel_noise_px : pixel_noise_px;
    return sigma * sigma;
  }
};

/// Inverse-depth initialisation: from the registered D435 depth where it is valid, otherwise
/// from a prior. The D435 depth noise sigma_z = z^2 s / (f B) makes the inverse-depth noise
/// s / (f B) independent of z (research notes, section 4.1). f is the focal length of the
/// depth imager, in whose pixels the disparity error s is counted (registration to the colour
/// image does not change it).
struct FilterDepthConfig {
  double min_depth_m = 0.2;              ///< depths below are treated as missing [m]
  double max_depth_m = 6.0;              ///< depths above are treated as missing [m]
  double subpixel_px = 0.08;             ///< D435 disparity noise s [px]
  double baseline_m = 0.05;              ///< D435 stereo baseline B [m]
  double focal_px = 384.2;               ///< D435 depth imager focal length f at 640 x 480 [px]
  double prior_inverse_depth = 0.5;      ///< rho without depth [1/m] (ROVIO: d0 = 2 m)
  double prior_inverse_depth_sigma = 0.35;  ///< its sigma [1/m] (ROVIO: relative variance 0.5)
  /// Without depth, use the median rho of the tracked features whose sigma_rho / rho is below
  /// this (at least 3 of them), with sigma 0.71 rho (ROVIO's relative variance 0.5), instead of
  /// the fixed prior; 0 disables.
  double median_max_relative_sigma = 0.3;
  /// Depth update (an extension; the paper uses depth only at initialisation): a tracked
  /// feature whose match has a valid depth also updates with z = cos(alpha) cos(beta) / rho,
  /// noise sigma_z = z^2 s / (f B) plus update_extra_sigma_m, gated at update_gate_chi2 (1 DoF).
  bool update = true;
  double update_extra_sigma_m = 0.01;  ///< added to the D435 sigma: registration, edges [m]
  double update_gate_chi2 = 6.63;      ///< chi-square, 1 DoF, 99 %
  /// A new feature's sigma_rho also includes update_extra_sigma_m (mapped to rho), as the
  /// depth update's noise does; false: the D435's alone (as before).
  bool init_includes_extra_sigma = false;
  /// At an occluding edge (Feature::depth_edge_step_m > 0, with features.depth.keypoint_depth
  /// "foreground") this fraction of the edge step is added to the depth sigma of the
  /// initialisation and of the depth update [1], for a keypoint that may belong to either
  /// surface. 0: the foreground cluster's depth is trusted as the D435's; 0, 0.1 and 0.25
  /// measured (README "Estimator settings, measured"): a widened sigma lets an edge feature's
  /// depth lag the truth, and the vehicle's position with it.
  double edge_sigma_fraction = 0.0;

  template <class Archive>
  void Serialize(Archive& a) {
    a.Field("update", update);
    a.Field("update_extra_sigma_m", update_extra_sigma_m);
    a.Field("update_gate_chi2", update_gate_chi2);
    a.Field("init_includes_extra_sigma", init_includes_extra_sigma);
    a.Field("edge_sigma_fraction", edge_sigma_fraction);
    a.Field("min_depth_m", min_depth_m);
    a.Field("max_depth_m", max_depth_m);
    a.Field("subpixel_px", subpixel_px);
    a.Field("baseline_m", baseline_m);
    a.Field("focal_px", focal_px);
    a.Field("prior_inverse_depth", prior_inverse_depth);
    a.Field("prior_inverse_depth_sigma", prior_inverse_depth_sigma);
    a.Field("median_max_relative_sigma", median_max_relative_sigma);
  }
  void Validate() const;

  /// The stereo pair these keys describe (filled from sensors.depth unless a scenario sets them).
  StereoDepthSpec stereo() const { return {focal_px, baseline_m, subpixel_px}; }
  /// What a measured depth's sigma has beyond the D435's z^2 s / (f B) [m], at an edge step
  /// behind it of edge_step_m [m]: in the depth update (update_extra_sigma_m and the edge), or
  /// at a feature's initialisation (the edge, and update_extra_sigma_m only with
  /// init_includes_extra_sigma).
  double ExtraDepthSigma(double edge_step_m, bool at_initialisation) const {
    const bool with_extra = !at_initialisation || init_includes_extra_sigma;
    return (with_extra ? update_extra_sigma_m : 0.0) + edge_sigma_fraction * edge_step_m;
  }
};

/// What the filter assumes of the colour camera's shutter (filled from sensors.camera and
/// sensors.camera_timing unless a scenario sets it; 0 = a global shutter, no smear). A frame's
/// time is the middle of its middle row's exposure.
struct FilterShutterConfig {
  /// Time between the exposures of consecutive rows [s]: a feature seen in row r was seen at
  /// the frame's time + (r - (rows - 1) / 2) row_readout_s, so its prediction moves with it.
  double row_readout_s = 0.0;
  /// Exposure over which the image smears [s]: a feature moving at u' px/s has its pixel noise
  /// grown along u' by the variance of a uniform smear, (u' exposure_s)^2 / 12.
  double exposure_s = 0.0;

  template <class Archive>
  void Serialize(Archive& a) {
    a.Field("row_readout_s", row_readout_s);
    a.Field("exposure_s", exposure_s);
  }
  void Validate() const;
};

/// Start from a static period: the mean specific force gives roll and pitch, the mean rate the
/// gyro bias; yaw and position start at zero.
struct FilterInitConfig {
  double static_duration_s = 1.0;     ///< length of the static window [s]
  double max_gyro_std = 0.01;         ///< the window is static if the rate std is below [rad/s]
  double max_accel_std = 0.2;         ///< ... and the specific-force std is below [m/s^2]
  double position_sigma = 1e-3;       ///< initial sigma of p_WI [m]
  double yaw_sigma = 1e-3;            ///< initial sigma of yaw [rad]
  /// Initial sigma of roll and pitch [rad]. A scenario fills it from its accelerometer (the
  /// starting bias sigma over g: the tilt a static window leaves, assumed_sensors.h); this
  /// default is for an IMU nothing is known of.
  double roll_pitch_sigma = 0.02;
  double velocity_sigma = 0.05;       ///< initial sigma of v [m/s]
  /// Initial sigmas of the biases. A scenario fills them from its IMU (turn-on bias, in-run
  /// stability and what the static window leaves of the white noise, sim/scenario/
  /// assumed_sensors.h); these defaults are for an IMU nothing is known of (ROVIO's order).
  double gyro_bias_sigma = 0.01;      ///< initial sigma of b_g [rad/s]
  double accel_bias_sigma = 0.05;     ///< initial sigma of b_a [m/s^2]

  template <class Archive>
  void Serialize(Archive& a) {
    a.Field("static_duration_s", static_duration_s);
    a.Field("max_gyro_std", max_gyro_std);
    a.Field("max_accel_std", max_accel_std);
    a.Field("position_sigma", position_sigma);
    a.Field("yaw_sigma", yaw_sigma);
    a.Field("roll_pitch_sigma", roll_pitch_sigma);
    a.Field("velocity_sigma", velocity_sigma);
    a.Field("gyro_bias_sigma", gyro_bias_sigma);
    a.Field("accel_bias_sigma", accel_bias_sigma);
  }
  void Validate() const;
};

/// When the filter declares itself diverged (ROVIO issue #41 lists the symptoms).
struct FilterHealthConfig {
  int max_gating_failure_frames = 10;  ///< frames in a row with matches but none used
  double max_velocity_sigma = 5.0;     ///< exploding velocity uncertainty [m/s]
  double max_roll_pitch_sigma = 0.5;   ///< exploding roll/pitch uncertainty [rad]
  double max_speed = 50.0;             ///< an implausible speed [m/s]

  template <class Archive>
  void Serialize(Archive& a) {
    a.Field("max_gating_failure_frames", max_gating_failure_frames);
    a.Field("max_velocity_sigma", max_velocity_sigma);
    a.Field("max_roll_pitch_sigma", max_roll_pitch_sigma);
    a.Field("max_speed", max_speed);
  }
  void Validate() const;
};

struct FilterConfig {
  double gravity = 9.81;  ///< magnitude of gravity, along -z of W [m/s^2]
  FilterImuNoiseConfig imu_noise;
  FilterExtrinsicsConfig extrinsics;
  FilterFeatureConfig features;
  FilterDepthConfig depth;
  FilterShutterConfig shutter;
  FilterInitConfig init;
  FilterHealthConfig health;

  template <class Archive>
  void Serialize(Archive& a) {
    a.Field("gravity", gravity);
    a.Field("imu_noise", imu_noise);
    a.Field("extrinsics", extrinsics);
    a.Field("features", features);
    a.Field("depth", depth);
    a.Field("shutter", shutter);
    a.Field("init", init);
    a.Field("health", health);
  }
  void Validate() const;
};

}  // namespace dve
