#pragma once

#include "estimator/core/config.h"

namespace dve {

/// When the colour camera's light is integrated and how its frames reach the estimator
/// (sensors.camera_timing). The exposure time itself is sensors.camera.exposure_s.
///
/// A frame's nominal time t is the middle of its middle row's exposure. Row r integrates over
/// exposure_s centred at t + (r - (rows - 1) / 2) row_readout_s (a rolling shutter; 0 is a
/// global shutter). The estimator receives the frame stamped t + time_offset_s + j, with j
/// uniform on [0, timestamp_jitter_s): the stamp is late by a fixed offset, which the
/// estimator does not know, and by a varying delay. Each frame is lost with drop_probability.
/// The D435's depth imagers have a global shutter and short exposures: depth is not smeared.
struct CameraTimingConfig {
  /// Smear the render over the exposure along the image motion that the camera's velocity and
  /// the true depth give (sim/sensors/motion_blur.h).
  bool motion_blur = true;
  /// Time between the exposures of consecutive rows [s]. Assumption for the D435's rolling-
  /// shutter OV2740 at 640 x 480: a readout of 24 ms over 480 rows.
  double row_readout_s = 5.0e-5;
  /// Camera stamp minus the true exposure time [s], unknown to the estimator; >= 0 (the loop
  /// delivers frames in time order, so a stamp cannot precede the IMU samples already given).
  double time_offset_s = 0.0;
  /// Width of the uniform extra delay of each stamp [s]. Assumption: host-side stamps of a
  /// USB camera vary by about a millisecond.
  double timestamp_jitter_s = 1.0e-3;
  /// Probability that a frame never reaches the estimator (each frame on its own).
  double drop_probability = 0.0;

  template <class Archive>
  void Serialize(Archive& a) {
    a.Field("motion_blur", motion_blur);
    a.Field("row_readout_s", row_readout_s);
    a.Field("time_offset_s", time_offset_s);
    a.Field("timestamp_jitter_s", timestamp_jitter_s);
    a.Field("drop_probability", drop_probability);
  }
  void Validate() const;

  /// The time over which the image smears, for an exposure of `exposure_s` [s]: all of it
  /// with motion_blur, none without.
  double SmearS(double exposure_s) const { return motion_blur ? exposure_s : 0.0; }
};

}  // namespace dve
