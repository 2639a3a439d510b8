#include "sim/sensors/imu_model.h"

#include <cmath>

namespace dve {
namespace {

/// I + diag(scale) + off-diagonal coupling, each entry drawn with its sigma.
Eigen::Matrix3d DrawErrorMatrix(double scale_sigma, double misalignment_sigma,
                                RandomStream& stream) {
  Eigen::Matrix3d m = Eigen::Matrix3d::Identity();
  for (int i = 0; i < 3; ++i) m(i, i) += scale_sigma * stream.Normal();
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      if (i != j) m(i, j) = misalignment_sigma * stream.Normal();
    }
  }
  return m;
}

const ImuConfig& Validated(const ImuConfig& config) {
  config.Validate();
  return config;
}

double SampleInterval(double rate_hz) {
  RequirePositive("rate_hz", rate_hz);
  return 1.0 / rate_hz;
}

}  // namespace

ImuSiteTruth ImuSiteFromBody(const BodyTruth& body, const Eigen::Vector3d& p_BI,
                             const Eigen::Quaterniond& q_BI) {
  ImuSiteTruth site;
  site.t = body.t;
  site.q_WI = body.q_WB * q_BI;
  site.w_WI_I = q_BI.conjugate() * body.w_WB_B;
  const Eigen::Vector3d lever_acc_B =
      body.dw_WB_B.cross(p_BI) + body.w_WB_B.cross(body.w_WB_B.cross(p_BI));
  site.a_WI_W = body.a_WB_W + body.q_WB * lever_acc_B;
  site.g_W = body.g_W;
  return site;
}

ImuModel::ImuModel(const ImuConfig& config, double rate_hz, RandomStream stream)
    : config_(Validated(config)),
      dt_s_(SampleInterval(rate_hz)),
      stream_(std::move(stream)),
      gyro_flicker_(config_.gyro_bias_instability, config_.gyro_noise_density,
                    config_.gyro_bias_random_walk, dt_s_,
                    RandomStream(stream_.seed(), "gyro_bias_instability")),
      accel_flicker_(config_.accel_bias_instability, config_.accel_noise_density,
                     config_.accel_bias_random_walk, dt_s_,
                     RandomStream(stream_.seed(), "accel_bias_instability")) {
  gyro_bias_ = config_.gyro_turn_on_bias_sigma * NormalVector();
  accel_bias_ = config_.accel_turn_on_bias_sigma * NormalVector();
  gyro_matrix_ = DrawErrorMatrix(config_.gyro_scale_factor_sigma,
                                 config_.gyro_misalignment_sigma, stream_);
  accel_matrix_ = DrawErrorMatrix(config_.accel_scale_factor_sigma,
                                  config_.accel_misalignment_sigma, stream_);
}

Eigen::Vector3d ImuModel::NormalVector() {
  const double x = stream_.Normal();
  const double y = stream_.Normal();
  const double z = stream_.Normal();
  return {x, y, z};
}

ImuReading ImuModel::Sample(const ImuSiteTruth& truth) {
  const double sqrt_dt = std::sqrt(dt_s_);
  const Eigen::Vector3d gyro_step = NormalVector();
  const Eigen::Vector3d accel_step = NormalVector();
  if (!first_sample_) {
    gyro_bias_ += config_.gyro_bias_random_walk * sqrt_dt * gyro_step;
    accel_bias_ += config_.accel_bias_random_walk * sqrt_dt * accel_step;
  }
  first_sample_ = false;
  const Eigen::Vector3d gyro_white = NormalVector();
  const Eigen::Vector3d accel_white = NormalVector();

  ImuReading reading;
  reading.gyro_bias_I = gyro_bias_ + gyro_flicker_.Next();
  reading.accel_bias_I = accel_bias_ + accel_flicker_.Next();
  reading.sample.t = truth.t;
  reading.sample.w_WI_I = gyro_matrix_ * truth.w_WI_I + reading.gyro_bias_I +
                          config_.gyro_noise_density / sqrt_dt * gyro_white;
  reading.sample.f_I = accel_matrix_ * truth.SpecificForce_I() + reading.accel_bias_I +
                       config_.accel_noise_density / sqrt_dt * accel_white;
  return reading;
}

}  // namespace dve
