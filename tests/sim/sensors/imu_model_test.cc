#include "sim/sensors/imu_model.h"

#include <gtest/gtest.h>

#include <cmath>
#include <algorithm>
#include <cstdio>
#include <string>
#include <cstring>
#include <vector>

#include "sim/sensors/allan_deviation.h"
#include "sim/sensors/bias_instability.h"

namespace dve {
namespace {

constexpr double kRateHz = 200.0;

ImuConfig Noiseless() {
  ImuConfig c;
  c.gyro_noise_density = c.gyro_bias_random_walk = 0.0;
  c.accel_noise_density = c.accel_bias_random_walk = 0.0;
  c.gyro_bias_instability = c.accel_bias_instability = 0.0;
  return c;
}

ImuSiteTruth AtRest(long k) {
  ImuSiteTruth site;
  site.t = k * PeriodNs(kRateHz);
  return site;
}

// An IMU mounted at the body origin, aligned with B.
ImuSiteTruth AtOrigin(const BodyTruth& body) {
  return ImuSiteFromBody(body, Eigen::Vector3d::Zero(), Eigen::Quaterniond::Identity());
}

TEST(ImuModelTest, AtRestAndLevelReadsPlusG) {
  const ImuConfig config;  // VN-100 preset
  ImuModel imu(config, kRateHz, RandomStream(31, "imu"));
  constexpr int kSamples = 2000;  // 10 s
  Eigen::Vector3d sum_f = Eigen::Vector3d::Zero(), sum_w = Eigen::Vector3d::Zero();
  for (int k = 0; k < kSamples; ++k) {
    const ImuReading r = imu.Sample(AtRest(k));
    sum_f += r.sample.f_I;
    sum_w += r.sample.w_WI_I;
  }
  const Eigen::Vector3d mean_f = sum_f / kSamples, mean_w = sum_w / kSamples;
  // White noise averages to sigma_a / sqrt(dt) / sqrt(n) = 4.3e-4 m/s^2; the bias walks by
  // sigma_ba sqrt(10 s / 3) = 9e-5 m/s^2 on average over the window: 5 sd of both is 2.2e-3.
  EXPECT_NEAR(mean_f.z(), 9.81, 2.2e-3);
  EXPECT_NEAR(mean_f.x(), 0.0, 2.2e-3);
  EXPECT_NEAR(mean_f.y(), 0.0, 2.2e-3);
  // Gyro: 6.11e-5 sqrt(200) / sqrt(2000) = 1.9e-5 rad/s white, 7e-6 rad/s walk: 5 sd = 1e-4.
  EXPECT_LT(mean_w.norm(), 1e-4 * std::sqrt(3.0));
}

// Two hours of a static, level IMU: the three gyro axes, then the three accelerometer axes
// with gravity taken out, one vector of samples each.
std::vector<std::vector<double>> TwoHourStaticLog(const ImuConfig& config, std::uint64_t seed) {
  ImuModel imu(config, kRateHz, RandomStream(seed, "imu"));
  constexpr long kSamples = 2L * 3600 * 200;
  std::vector<std::vector<double>> axes(6, std::vector<double>(kSamples));
  const Eigen::Vector3d g_I(0.0, 0.0, 9.81);
  for (long k = 0; k < kSamples; ++k) {
    const ImuReading r = imu.Sample(AtRest(k));
    for (int i = 0; i < 3; ++i) {
      axes[i][k] = r.sample.w_WI_I[i];
      axes[3 + i][k] = r.sample.f_I[i] - g_I[i];
    }
  }
  return axes;
}

TEST(ImuModelTest, AllanDeviationOfATwoHourStaticLogRecoversTheDensities) {
  // Without the bias instability, whose flicker would cover the random walk's line.
  ImuConfig config;
  config.gyro_bias_instability = config.accel_bias_instability = 0.0;
  const std::vector<std::vector<double>> axes = TwoHourStaticLog(config, 32);
  const double dt = 1.0 / kRateHz;
  for (const bool gyro : {true, false}) {
    const double white = gyro ? config.gyro_noise_density : config.accel_noise_density;
    const double walk = gyro ? config.gyro_bias_random_walk : config.accel_bias_random_walk;
    std::vector<std::vector<AllanPoint>> curves;
    for (int axis = gyro ? 0 : 3; axis < (gyro ? 3 : 6); ++axis) {
      curves.push_back(AllanDeviationCurve(axes[axis], dt, 10));
      // White-noise region: tau from 0.05 s to 2 s, where the walk adds below 0.1 % of the
      // Allan variance (K^2 tau / 3 against N^2 / tau: the two meet at 26 s for the gyro and
      // 48 s for the accelerometer). Over 7200 s the value read at 1 s scatters by 0.3 % (sd
      // over 12 seeds x 6 axes), so 10 % is far outside chance.
      const double n_measured = ReadAllanLine(curves.back(), 0.05, 2.0, -0.5, 1.0);
      EXPECT_NEAR(n_measured, white, 0.10 * white) << "axis " << axis;
      // The slope of the same region is -1/2 (sd about 0.005 over the seeds).
      EXPECT_NEAR(FitAllanSlope(curves.back(), 0.05, 2.0), -0.5, 0.05) << "axis " << axis;
    }
    // Bias random walk: the slope +1/2 line read at 3 s. Two hours hold few long clusters, so
    // the three axes are pooled, the white part (N measured above) is taken out of the Allan
    // variance, and the line is fitted over 30 s to 400 s. Over 15 seeds x 2 sensors this
    // estimate scattered by 5.4 % (sd; worst 15 %), so the 20 % is 3.7 sd.
    const std::vector<AllanPoint> pooled = PoolAllanCurves(curves);
    const double n_pooled = ReadAllanLine(pooled, 0.05, 2.0, -0.5, 1.0);
    const double k_measured =
        ReadAllanLine(RemoveWhiteNoise(pooled, n_pooled), 30.0, 400.0, 0.5, 3.0);
    EXPECT_NEAR(k_measured, walk, 0.20 * walk) << (gyro ? "gyro" : "accel");
    std::printf("Allan %s: N %.4g (preset %.4g), K %.4g (preset %.4g)\n", gyro ? "gyro" : "accel",
                n_pooled, white, k_measured, walk);
  }
}

TEST(ImuModelTest, AllanDeviationOfATwoHourStaticLogShowsTheBiasStabilityFloor) {
  const ImuConfig config;  // VN-100 preset: 10 deg/h and 0.04 mg
  const std::vector<std::vector<double>> axes = TwoHourStaticLog(config, 32);
  const double dt = 1.0 / kRateHz;
  for (const bool gyro : {true, false}) {
    const char* sensor = gyro ? "gyro" : "accel";
    const double stability = gyro ? config.gyro_bias_instability : config.accel_bias_instability;
    const double white = gyro ? config.gyro_noise_density : config.accel_noise_density;
    const double walk = gyro ? config.gyro_bias_random_walk : config.accel_bias_random_walk;
    std::vector<std::vector<AllanPoint>> curves;
    for (int axis = gyro ? 0 : 3; axis < (gyro ? 3 : 6); ++axis) {
      curves.push_back(AllanDeviationCurve(axes[axis], dt, 10));
      // White noise: slope -1/2 below 0.2 s, where the flicker adds under 10 % of the variance
      // (seeds 1-8: -0.497 to -0.501).
      EXPECT_NEAR(FitAllanSlope(curves.back(), 0.01, 0.2), -0.5, 0.05) << "axis " << axis;
    }
    const std::vector<AllanPoint> pooled = PoolAllanCurves(curves);
    // The floor: the curve's minimum, as allan_variance_ros reads "bias instability". Seeds
    // 1-8 of both sensors gave 0.91 to 1.03 of the spec (sd 0.03).
    const auto lowest = std::min_element(
        pooled.begin(), pooled.end(),
        [](const AllanPoint& a, const AllanPoint& b) { return a.adev < b.adev; });
    EXPECT_NEAR(lowest->adev, stability, 0.20 * stability) << sensor;
    // Random walk: slope +1/2 over 100-800 s, once the model's white and flicker parts are
    // taken out of the Allan variance. Two hours hold few clusters that long: seeds 1-8 of
    // both sensors gave 0.26 to 0.66 (mean 0.49, sd 0.11), hence the wide bound; without the
    // walk the rest would be scatter around zero.
    const double flicker_variance =
        BiasInstability(stability, white, walk, dt, RandomStream(1, "unused")).component_variance();
    const std::vector<AllanPoint> walk_part = RemoveVariance(pooled, [&](double tau) {
      return ImuAllanVariance(white, 0.0, flicker_variance, tau);
    });
    const double walk_slope = FitAllanSlope(walk_part, 100.0, 800.0);
    EXPECT_NEAR(walk_slope, 0.5, 0.3) << sensor;
    std::printf("Allan %s: floor %.4g at %.3g s (spec %.4g), walk slope %.3f\n", sensor,
                lowest->adev, lowest->tau_s, stability, walk_slope);
  }
}

TEST(ImuModelTest, BiasInstabilityBelowTheNoiseFloorIsRejected) {
  ImuConfig config;
  // White noise and random walk alone give sqrt(2 N K / sqrt(3)) = 1.68e-5 rad/s.
  config.gyro_bias_instability = 1.5e-5;
  try {
    config.Validate();
    FAIL() << "expected a ConfigError";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("gyro_bias_instability"), std::string::npos) << e.what();
  }
  EXPECT_THROW(BiasInstability(1.5e-5, config.gyro_noise_density, config.gyro_bias_random_walk,
                               0.005, RandomStream(1, "imu")),
               std::invalid_argument);
}

TEST(ImuModelTest, BiasInstabilityHasItsOwnStream) {
  // Turning the flicker off leaves the white noise and random walk as they were: the sample
  // minus its recorded bias is the same.
  ImuConfig off;
  off.gyro_bias_instability = off.accel_bias_instability = 0.0;
  ImuModel with(ImuConfig{}, kRateHz, RandomStream(5, "imu"));
  ImuModel without(off, kRateHz, RandomStream(5, "imu"));
  for (long k = 0; k < 100; ++k) {
    const ImuReading a = with.Sample(AtRest(k));
    const ImuReading b = without.Sample(AtRest(k));
    EXPECT_NEAR((a.sample.w_WI_I - a.gyro_bias_I - (b.sample.w_WI_I - b.gyro_bias_I)).norm(), 0.0,
                1e-15);
    EXPECT_NE(a.gyro_bias_I, b.gyro_bias_I);
  }
}

TEST(ImuModelTest, RotatingOffCentreReadsTheCentripetalAcceleration) {
  const double r = 0.3;
  const Eigen::Vector3d p_BI(r, 0.0, 0.0);
  ImuModel imu(Noiseless(), kRateHz, RandomStream(33, "imu"));
  const double omega = 2.0;  // rad/s about the world (and body) z axis
  for (long k = 0; k < 400; ++k) {
    BodyTruth body;
    body.t = k * PeriodNs(kRateHz);
    const double angle = omega * ToSeconds(body.t);
    body.q_WB = Eigen::Quaterniond(Eigen::AngleAxisd(angle, Eigen::Vector3d::UnitZ()));
    body.w_WB_B = Eigen::Vector3d(0.0, 0.0, omega);
    const ImuReading reading =
        imu.Sample(ImuSiteFromBody(body, p_BI, Eigen::Quaterniond::Identity()));
    // The site moves on a circle of radius r: it accelerates towards the axis by omega^2 r,
    // i.e. along -x of I; plus the +g of standing level. Noise is off, so only rounding is
    // left (1e-12).
    EXPECT_NEAR(reading.sample.f_I.x(), -omega * omega * r, 1e-12);
    EXPECT_NEAR(reading.sample.f_I.y(), 0.0, 1e-12);
    EXPECT_NEAR(reading.sample.f_I.z(), 9.81, 1e-12);
    EXPECT_NEAR((reading.sample.w_WI_I - body.w_WB_B).norm(), 0.0, 1e-15);
  }
}

TEST(ImuModelTest, AngularAccelerationAddsTheTangentialTerm) {
  BodyTruth body;
  body.dw_WB_B = Eigen::Vector3d(0.0, 0.0, 3.0);
  const ImuSiteTruth site =
      ImuSiteFromBody(body, Eigen::Vector3d(0.5, 0.0, 0.0), Eigen::Quaterniond::Identity());
  // dw x p = (0, 0, 3) x (0.5, 0, 0) = (0, 1.5, 0) m/s^2, exact in floating point.
  EXPECT_EQ(site.a_WI_W, Eigen::Vector3d(0.0, 1.5, 0.0));
}

TEST(ImuModelTest, MountRotationExpressesTheReadingInI) {
  ImuModel imu(Noiseless(), kRateHz, RandomStream(34, "imu"));
  BodyTruth body;
  body.w_WB_B = Eigen::Vector3d(0.0, 0.2, 0.0);
  // I yawed by 90 deg in B: I's x axis along B's y axis.
  const Eigen::Quaterniond q_BI(Eigen::AngleAxisd(3.14159265358979323846 / 2.0,
                                                  Eigen::Vector3d::UnitZ()));
  const ImuReading reading = imu.Sample(ImuSiteFromBody(body, Eigen::Vector3d::Zero(), q_BI));
  EXPECT_NEAR((reading.sample.w_WI_I - Eigen::Vector3d(0.2, 0.0, 0.0)).norm(), 0.0, 1e-15);
  EXPECT_NEAR((reading.sample.f_I - Eigen::Vector3d(0.0, 0.0, 9.81)).norm(), 0.0, 1e-14);
}

TEST(ImuModelTest, TurnOnErrorsAreAppliedAndRecorded) {
  ImuConfig config = Noiseless();
  config.gyro_turn_on_bias_sigma = 0.01;
  config.accel_turn_on_bias_sigma = 0.1;
  config.gyro_scale_factor_sigma = 0.01;
  config.accel_misalignment_sigma = 0.005;
  ImuModel imu(config, kRateHz, RandomStream(35, "imu"));
  BodyTruth body;
  body.w_WB_B = Eigen::Vector3d(0.3, -0.2, 0.1);
  const ImuReading reading = imu.Sample(AtOrigin(body));
  EXPECT_GT(reading.gyro_bias_I.norm(), 0.0);
  EXPECT_GT(reading.accel_bias_I.norm(), 0.0);
  EXPECT_NE(imu.gyro_error_matrix().diagonal(), Eigen::Vector3d::Ones());
  EXPECT_EQ(imu.accel_error_matrix().diagonal(), Eigen::Vector3d::Ones());
  // Without noise the reading is exactly the error model applied to the truth.
  const Eigen::Vector3d expected_w = imu.gyro_error_matrix() * body.w_WB_B + reading.gyro_bias_I;
  const Eigen::Vector3d expected_f =
      imu.accel_error_matrix() * Eigen::Vector3d(0.0, 0.0, 9.81) + reading.accel_bias_I;
  EXPECT_NEAR((reading.sample.w_WI_I - expected_w).norm(), 0.0, 1e-15);
  EXPECT_NEAR((reading.sample.f_I - expected_f).norm(), 0.0, 1e-14);
  // With no random walk the bias stays at its turn-on value.
  const ImuReading later = imu.Sample(AtOrigin(body));
  EXPECT_EQ(later.gyro_bias_I, reading.gyro_bias_I);
}

TEST(ImuModelTest, RecordedBiasIsTheOneInTheSample) {
  ImuConfig config;
  config.gyro_noise_density = 0.0;  // only the bias separates reading and truth
  config.accel_noise_density = 0.0;
  config.gyro_bias_random_walk = 1e-3;
  ImuModel imu(config, kRateHz, RandomStream(36, "imu"));
  for (long k = 0; k < 100; ++k) {
    const ImuReading r = imu.Sample(AtRest(k));
    EXPECT_EQ(r.sample.w_WI_I, r.gyro_bias_I);
  }
}

TEST(ImuModelTest, SameSeedIsByteIdenticalAndAnotherStreamDiffers) {
  const ImuConfig config;
  ImuModel a(config, kRateHz, RandomStream(5, "imu")), b(config, kRateHz, RandomStream(5, "imu")),
      c(config, kRateHz, RandomStream(5, "imu_2"));
  bool any_difference = false;
  for (long k = 0; k < 100; ++k) {
    const ImuReading ra = a.Sample(AtRest(k)), rb = b.Sample(AtRest(k)),
                     rc = c.Sample(AtRest(k));
    EXPECT_EQ(std::memcmp(ra.sample.f_I.data(), rb.sample.f_I.data(), sizeof(double) * 3), 0);
    EXPECT_EQ(std::memcmp(ra.sample.w_WI_I.data(), rb.sample.w_WI_I.data(), sizeof(double) * 3), 0);
    any_difference |= ra.sample.f_I != rc.sample.f_I;
  }
  EXPECT_TRUE(any_difference);
}

TEST(ImuModelTest, RejectsABadRate) {
  EXPECT_THROW(ImuModel(ImuConfig{}, 0.0, RandomStream(1, "imu")), ConfigError);
}

}  // namespace
}  // namespace dve
