#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <opencv2/core/mat.hpp>

#include "estimator/core/measurements.h"

/// Motion blur and rolling shutter of the colour camera, from the image motion that the
/// camera's own velocity and the true depth give (a static world).
///
/// Why a flow-based smear and not sub-frame rendering: a render costs 2-3 ms on llvmpipe, so
/// the 5-10 sub-frames a 4-px blur needs would cost 10-30 ms a frame, against the sensor
/// models' 4 ms. The smear samples the one render along each pixel's motion, in the linear
/// render before the photon model, as the sensor integrates light. What it cannot show: the
/// parts of the scene that the motion uncovers (they are not in the render), and moving
/// objects (the worlds have none).
namespace dve {

/// Velocity of the camera's optical frame C relative to the world, expressed in C.
struct CameraTwist {
  Eigen::Vector3d v_WC_C = Eigen::Vector3d::Zero();  ///< linear velocity of C's origin [m/s]
  Eigen::Vector3d w_WC_C = Eigen::Vector3d::Zero();  ///< angular velocity [rad/s]
};

/// The twist of a camera at pose X_WC rigidly carried by a body at p_WB, q_WB moving with
/// v_WB_W and w_WB_B: v_WC = v_WB + w x (p_WC - p_WB), both rotated into C.
CameraTwist CameraTwistOnBody(const Eigen::Vector3d& p_WB, const Eigen::Quaterniond& q_WB,
                              const Eigen::Vector3d& v_WB_W, const Eigen::Vector3d& w_WB_B,
                              const Eigen::Isometry3d& X_WC);

/// Image velocity [px/s] of the static point seen at pixel (u, v) [px] with planar depth z [m]
/// (0: no return, taken as infinitely far) for a camera moving with `twist` (the motion field
/// of Longuet-Higgins and Prazdny, in normalised coordinates x, y):
///   dx/dt = (-v_x + x v_z) / z + x y w_x - (1 + x^2) w_y + y w_z
///   dy/dt = (-v_y + y v_z) / z + (1 + y^2) w_x - x y w_y - x w_z
Eigen::Vector2d ImageVelocity(const CameraIntrinsics& k, const CameraTwist& twist, double u,
                              double v, double z);

/// When each row collects light: row r over exposure_s centred at the frame's time plus
/// (r - (rows - 1) / 2) row_readout_s.
struct ShutterTiming {
  double exposure_s = 0.0;     ///< [s]; 0 for no blur
  double row_readout_s = 0.0;  ///< [s]; 0 for a global shutter
};

/// The render as the sensor integrates it: pixel q of row r averages the render along
/// q - flow(q) s for s over the row's exposure interval (relative to the frame's time), with
/// flow(q) = ImageVelocity at q's true depth (depths under 1 mm count as 1 mm). The render is
/// taken as constant over each pixel and extended beyond the image by its border pixels, and
/// the path's integral is exact: running sums along the rows (or, for a path that moves more
/// in v than in u, down the columns) give each run of the path between two line crossings as a
/// difference of two sums, whatever its length. An edge moving L px during the exposure so
/// becomes a linear ramp L px wide. Paths under half a pixel along their major axis are
/// sampled at the middle of each run instead (within half a pixel of exact).
/// `render_bgr`: CV_8UC3, linear in the light; `true_depth`: CV_32FC1 planar depth [m] of the
/// same size, 0 where nothing was hit. Writes CV_8UC3 into `out` (not `render_bgr`'s buffer),
/// rounded half up. Throws std::invalid_argument for other types or sizes and for a twist or
/// timing that is not finite.
void IntegrateExposure(const cv::Mat& render_bgr, const cv::Mat& true_depth,
                       const CameraIntrinsics& k, const CameraTwist& twist,
                       const ShutterTiming& timing, cv::Mat& out);

}  // namespace dve
