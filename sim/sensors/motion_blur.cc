#include "sim/sensors/motion_blur.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

namespace dve {

CameraTwist CameraTwistOnBody(const Eigen::Vector3d& p_WB, const Eigen::Quaterniond& q_WB,
                              const Eigen::Vector3d& v_WB_W, const Eigen::Vector3d& w_WB_B,
                              const Eigen::Isometry3d& X_WC) {
  const Eigen::Vector3d w_WB_W = q_WB * w_WB_B;
  const Eigen::Vector3d v_WC_W = v_WB_W + w_WB_W.cross(X_WC.translation() - p_WB);
  const Eigen::Matrix3d R_CW = X_WC.linear().transpose();
  return {R_CW * v_WC_W, R_CW * w_WB_W};
}

Eigen::Vector2d ImageVelocity(const CameraIntrinsics& k, const CameraTwist& twist, double u,
                              double v, double z) {
  const double x = (u - k.cx) / k.fx, y = (v - k.cy) / k.fy;
  const double inv_z = z > 0.0 ? 1.0 / z : 0.0;
  const Eigen::Vector3d& t = twist.v_WC_C;
  const Eigen::Vector3d& w = twist.w_WC_C;
  const double dx =
      inv_z * (-t.x() + x * t.z()) + x * y * w.x() - (1.0 + x * x) * w.y() + y * w.z();
  const double dy =
      inv_z * (-t.y() + y * t.z()) + (1.0 + y * y) * w.x() - x * y * w.y() - x * w.z();
  return {k.fx * dx, k.fy * dy};
}

void IntegrateExposure(const cv::Mat& render_bgr, const cv::Mat& true_depth,
                       const CameraIntrinsics& k, const CameraTwist& twist,
                       const ShutterTiming& timing, cv::Mat& out) {
  if (render_bgr.type() != CV_8UC3 || true_depth.type() != CV_32FC1 ||
      render_bgr.size() != true_depth.size()) {
    throw std::invalid_argument(
        "IntegrateExposure: needs a CV_8UC3 render and a CV_32FC1 depth of the same size, got "
        "types " + std::to_string(render_bgr.type()) + " and " + std::to_string(true_depth.type()));
  }
  if (out.data == render_bgr.data) {
    throw std::invalid_argument("IntegrateExposure: `out` must not share the render's buffer");
  }
  out.create(render_bgr.size(), CV_8UC3);
  const int rows = render_bgr.rows, cols = render_bgr.cols;
  if (twist.v_WC_C.isZero(0.0) && twist.w_WC_C.isZero(0.0)) {
    render_bgr.copyTo(out);  // no image motion: every path is one point
    return;
  }
  // The motion field in single precision, pixel by pixel (ImageVelocity, unrolled): float
  // keeps the positions to 1e-4 px, far below the nearest-pixel sampling.
  const float fx = static_cast<float>(k.fx), fy = static_cast<float>(k.fy);
  const float vx = static_cast<float>(twist.v_WC_C.x()), vy = static_cast<float>(twist.v_WC_C.y()),
              vz = static_cast<float>(twist.v_WC_C.z());
  const float wx = static_cast<float>(twist.w_WC_C.x()), wy = static_cast<float>(twist.w_WC_C.y()),
              wz = static_cast<float>(twist.w_WC_C.z());
  const float exposure = static_cast<float>(timing.exposure_s);
  const std::uint8_t* const base = render_bgr.data;
  const std::size_t row_step = render_bgr.step;
  // Positions along a path in 16.16 fixed point, offset by half a pixel so that the integer
  // part is the nearest pixel; clamped to the border pixels only when the path leaves the
  // image (a straight path is inside when both ends are).
  constexpr float kOne = 65536.0f;
  const std::int32_t u_max = ((cols - 1) << 16) + 0xFFFF, v_max = ((rows - 1) << 16) + 0xFFFF;
  const auto fixed = [](float p) { return static_cast<std::int32_t>((p + 0.5f) * kOne); };
  const auto pixel = [&](std::int32_t u, std::int32_t v) {
    return base + (v >> 16) * row_step + 3 * (u >> 16);
  };
  thread_local std::vector<float> xs;  // normalised x of each column
  xs.resize(cols);
  for (int c = 0; c < cols; ++c) xs[c] = static_cast<float>((c - k.cx) / k.fx);
  for (int r = 0; r < rows; ++r) {
    const float row_time = static_cast<float>((r - 0.5 * (rows - 1)) * timing.row_readout_s);
    // The path runs from q - flow (row_time - T/2) to q - flow (row_time + T/2).
    const float lead = 0.5f * exposure - row_time;
    const float y = static_cast<float>((r - k.cy) / k.fy);
    const float* z_row = true_depth.ptr<float>(r);
    std::uint8_t* o = out.ptr<std::uint8_t>(r);
    for (int c = 0; c < cols; ++c, o += 3) {
      const float x = xs[c];
      const float inv_z = z_row[c] > 0.0f ? 1.0f / z_row[c] : 0.0f;
      const float flow_u =
          fx * (inv_z * (-vx + x * vz) + x * y * wx - (1.0f + x * x) * wy + y * wz);
      const float flow_v =
          fy * (inv_z * (-vy + y * vz) + (1.0f + y * y) * wx - x * y * wy - x * wz);
      const float u0 = c + flow_u * lead, v0 = r + flow_v * lead;
      const float du = flow_u * exposure, dv = flow_v * exposure;
      const float length_sq = du * du + dv * dv;
      if (length_sq < 0.25f) {  // under half a pixel: one sample, at the path's middle
        const std::uint8_t* p = pixel(std::clamp(fixed(u0 - 0.5f * du), 0, u_max),
                                      std::clamp(fixed(v0 - 0.5f * dv), 0, v_max));
        o[0] = p[0], o[1] = p[1], o[2] = p[2];
        continue;
      }
      // Samples at the middles of `samples` equal parts of the path, each at most 1 px long.
      const int samples = static_cast<int>(std::ceil(std::sqrt(length_sq)));
      const float part = 1.0f / samples;
      std::int32_t u = fixed(u0 - 0.5f * part * du), v = fixed(v0 - 0.5f * part * dv);
      const auto step_u = static_cast<std::int32_t>(-du * part * kOne);
      const auto step_v = static_cast<std::int32_t>(-dv * part * kOne);
      const std::int32_t u_end = u + step_u * (samples - 1), v_end = v + step_v * (samples - 1);
      const bool inside = std::min(u, u_end) >= 0 && std::max(u, u_end) <= u_max &&
                          std::min(v, v_end) >= 0 && std::max(v, v_end) <= v_max;
      int sum0 = 0, sum1 = 0, sum2 = 0;
      if (inside) {
        for (int j = 0; j < samples; ++j, u += step_u, v += step_v) {
          const std::uint8_t* p = pixel(u, v);
          sum0 += p[0], sum1 += p[1], sum2 += p[2];
        }
      } else {
        for (int j = 0; j < samples; ++j, u += step_u, v += step_v) {
          const std::uint8_t* p = pixel(std::clamp(u, 0, u_max), std::clamp(v, 0, v_max));
          sum0 += p[0], sum1 += p[1], sum2 += p[2];
        }
      }
      o[0] = static_cast<std::uint8_t>(sum0 * part + 0.5f);
      o[1] = static_cast<std::uint8_t>(sum1 * part + 0.5f);
      o[2] = static_cast<std::uint8_t>(sum2 * part + 0.5f);
    }
  }
}

}  // namespace dve
