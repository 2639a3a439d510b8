#pragma once

/// The depth noise of a stereo camera (Intel RealSense D435), written once: the simulator's
/// depth model, the front end's depth score and the filter's depth noise all call it.
namespace dve {

/// A stereo pair's noise: disparity d = f B / z [px] with an RMS error of subpixel_px, so to
/// first order sigma_z = z^2 subpixel_px / (f B) and sigma_(1/z) = subpixel_px / (f B).
/// f is the focal length of the stereo imagers, in whose pixels the disparity is counted; a
/// depth image registered to another camera keeps that noise.
struct StereoDepthSpec {
  double focal_px = 384.2;   ///< focal length of the stereo imagers f [px] (D435, 640x480)
  double baseline_m = 0.05;  ///< stereo baseline B [m]
  double subpixel_px = 0.08; ///< RMS disparity error [px] (Intel's recommended figure)

  /// sigma_z [m] at planar depth z [m].
  double DepthSigma(double z_m) const { return z_m * z_m * InverseDepthSigma(); }
  /// sigma of 1/z [1/m], the same at every depth.
  double InverseDepthSigma() const { return subpixel_px / (focal_px * baseline_m); }
};

}  // namespace dve
