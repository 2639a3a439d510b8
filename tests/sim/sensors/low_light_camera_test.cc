#include "sim/sensors/low_light_camera.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <utility>
#include <vector>

#include <opencv2/core.hpp>

namespace dve {
namespace {

struct Moments {
  double mean = 0.0;
  double variance = 0.0;
};

Moments RawMoments(const cv::Mat& raw) {
  cv::Scalar mean, stddev;
  cv::meanStdDev(raw.reshape(1), mean, stddev);
  return {mean[0], stddev[0] * stddev[0]};
}

bool SameBytes(const cv::Mat& a, const cv::Mat& b) {
  return a.size() == b.size() && a.type() == b.type() && a.isContinuous() && b.isContinuous() &&
         std::memcmp(a.data, b.data, a.total() * a.elemSize()) == 0;
}

cv::Mat Uniform(int code, int rows = 480, int cols = 640) {
  return cv::Mat(rows, cols, CV_8UC3, cv::Scalar(code, code, code));
}

// A long exposure, so that dark current (20 e-/s * 0.5 s = 10 e-) matters beside read noise.
CameraNoiseConfig LongExposure() {
  CameraNoiseConfig c;
  c.exposure_s = 0.5;
  return c;
}

TEST(LowLightCameraTest, DarkFrameMeanAndVarianceMatchEmva) {
  for (const CameraNoiseConfig& config : {CameraNoiseConfig{}, LongExposure()}) {
    const LowLightCamera camera(config);
    RandomStream stream(11, "camera");
    const Moments m = RawMoments(camera.Apply(Uniform(0), stream).raw_dn);
    const EmvaPrediction p = PredictEmva(config, 0.0);
    // 921600 values: the sampling error of the mean is sigma/960 and of the variance
    // sqrt(2/921600) = 0.15 %. The 5 % of the issue covers what EMVA's linear model leaves
    // out: quantisation adds 1/12 DN^2 only approximately (Sheppard; sigma_y >= 1.2 DN here)
    // and the ADC clips at 0 (3.5 sigma below the mean at the preset).
    std::printf("dark frame, exposure %g s: mean %.4f DN (EMVA %.4f), variance %.4f DN^2 (EMVA %.4f)\n",
                config.exposure_s, m.mean, p.mean_dn, m.variance, p.variance_dn2);
    EXPECT_NEAR(m.mean, p.mean_dn, 0.05 * p.mean_dn) << "exposure " << config.exposure_s;
    EXPECT_NEAR(m.variance, p.variance_dn2, 0.05 * p.variance_dn2)
        << "exposure " << config.exposure_s;
  }
}

TEST(LowLightCameraTest, SnrAgainstSignalFollowsTheModel) {
  const CameraNoiseConfig config;
  const LowLightCamera camera(config);
  RandomStream stream(12, "camera");
  const double dark_mean = RawMoments(camera.Apply(Uniform(0), stream).raw_dn).mean;
  // Codes from a few photo-electrons (read-noise limited) to about half the ADC range (shot
  // noise limited), below where the top code clips the distribution.
  for (const int code : {8, 20, 40, 70, 110, 160, 190}) {
    const double photons = PhotonsPerPixel(config, code / 255.0);
    const Moments m = RawMoments(camera.Apply(Uniform(code, 200, 200), stream).raw_dn);
    const double measured_snr = (m.mean - dark_mean) / std::sqrt(m.variance);
    const double predicted_snr = PredictEmva(config, photons).snr;
    std::printf("code %3d, %7.2f photons: SNR %.3f (EMVA %.3f)\n", code, photons, measured_snr,
                predicted_snr);
    // 120000 values per code: the SNR estimate scatters by about 0.3 %; 5 % leaves room for
    // the approximate 1/12 DN^2 of quantisation.
    EXPECT_NEAR(measured_snr, predicted_snr, 0.05 * predicted_snr)
        << "code " << code << ", " << photons << " photons";
  }
}

TEST(LowLightCameraTest, TablesHoldTheEmvaDistribution) {
  const CameraNoiseConfig config;
  const LowLightCamera camera(config);
  for (int code = 0; code <= 190; code += 10) {
    double total = 0, mean = 0, second = 0;
    for (int dn = 0; dn <= config.adc_max_dn(); ++dn) {
      const double p = camera.OutputProbability(code, dn);
      total += p;
      mean += p * dn;
      second += p * dn * dn;
    }
    const EmvaPrediction e =
        PredictEmva(config, PhotonsPerPixel(config, code / 255.0));
    // The table is exact, so only EMVA's approximations remain: Sheppard's 1/12 DN^2 and the
    // clip at 0 DN (both below 2 % at sigma_y >= 1.2 DN, 3.5 sigma above 0).
    EXPECT_NEAR(total, 1.0, 1e-12) << "code " << code;  // normalised in double
    EXPECT_NEAR(mean, e.mean_dn, 0.02 * e.mean_dn) << "code " << code;
    EXPECT_NEAR(second - mean * mean, e.variance_dn2, 0.02 * e.variance_dn2) << "code " << code;
  }
}

TEST(LowLightCameraTest, SampledHistogramMatchesTheTable) {
  const LowLightCamera camera(CameraNoiseConfig{});
  RandomStream stream(13, "camera");
  for (const int code : {0, 100}) {
    const cv::Mat raw = camera.Apply(Uniform(code), stream).raw_dn.reshape(1);
    const int max_dn = CameraNoiseConfig{}.adc_max_dn();
    std::vector<double> counts(max_dn + 1, 0.0);
    for (auto it = raw.begin<std::uint16_t>(); it != raw.end<std::uint16_t>(); ++it) ++counts[*it];
    // Pearson chi-square over the bins with at least 20 expected counts (the rest pooled).
    const double n = static_cast<double>(raw.total());
    double chi2 = 0.0, pooled_observed = 0.0, pooled_expected = 0.0;
    int bins = 0;
    for (int dn = 0; dn <= max_dn; ++dn) {
      const double expected = n * camera.OutputProbability(code, dn);
      if (expected < 20.0) {
        pooled_observed += counts[dn];
        pooled_expected += expected;
        continue;
      }
      chi2 += (counts[dn] - expected) * (counts[dn] - expected) / expected;
      ++bins;
    }
    if (pooled_expected > 0.0) {
      chi2 += (pooled_observed - pooled_expected) * (pooled_observed - pooled_expected) /
              std::max(pooled_expected, 1.0);
      ++bins;
    }
    // chi-square with bins - 1 degrees of freedom: mean k, sd sqrt(2k); mean + 5 sd bounds it.
    const double dof = bins - 1;
    EXPECT_LT(chi2, dof + 5.0 * std::sqrt(2.0 * dof)) << "code " << code << ", " << bins << " bins";
  }
}

TEST(LowLightCameraTest, DarkerScaleGivesLowerMean) {
  cv::Mat gradient(240, 256, CV_8UC3);
  for (int r = 0; r < gradient.rows; ++r) {
    for (int c = 0; c < gradient.cols; ++c) gradient.at<cv::Vec3b>(r, c) = cv::Vec3b(c * 200 / 255, c * 200 / 255, c * 200 / 255);
  }
  std::vector<double> raw_above_dark;
  double previous_shown = 1e9;
  for (const double scale : {1.0, 0.1, 0.01}) {
    CameraNoiseConfig config;
    config.illuminance_scale = scale;
    const LowLightCamera camera(config);
    RandomStream stream(14, "camera");
    const CameraImage image = camera.Apply(gradient, stream);
    const double shown = cv::mean(image.bgr)[0];
    EXPECT_LT(shown, previous_shown) << "scale " << scale;
    previous_shown = shown;
    raw_above_dark.push_back(RawMoments(image.raw_dn).mean - PredictEmva(config, 0.0).mean_dn);
  }
  // Below saturation the raw signal above the dark level is linear in the light: each tenfold
  // darker scale divides it by 10. At scale 0.01 the signal is about 16 DN and the mean of
  // 184320 values of sd 22 DN carries 0.05 DN (0.3 %) of noise, so 3 % is many sd.
  std::printf("raw signal above dark at scale 1, 0.1, 0.01: %.3f, %.4f, %.5f DN\n",
              raw_above_dark[0], raw_above_dark[1], raw_above_dark[2]);
  EXPECT_NEAR(raw_above_dark[0] / raw_above_dark[1], 10.0, 0.3);
  EXPECT_NEAR(raw_above_dark[1] / raw_above_dark[2], 10.0, 0.3);
}

TEST(LowLightCameraTest, OutputSubtractsBlackLevelAndEncodesGamma) {
  CameraNoiseConfig config;
  config.read_noise_e = 0.0;
  config.dark_current_e_per_s = 0.0;
  config.white_photon_rate_per_s = 0.0;  // every pixel reads exactly the black level
  const LowLightCamera camera(config);
  RandomStream stream(15, "camera");
  const CameraImage image = camera.Apply(Uniform(255, 4, 4), stream);
  EXPECT_EQ(cv::countNonZero(image.raw_dn.reshape(1) != config.black_level_dn), 0);
  EXPECT_EQ(cv::countNonZero(image.bgr.reshape(1)), 0);
}

// EMVA 1288's photon transfer method: over levels from dark to near saturation, the variance
// of the raw signal above the dark frame's against its mean is a line whose slope is the
// system gain K.
TEST(LowLightCameraTest, PhotonTransferCurveSlopeIsTheSystemGain) {
  const CameraNoiseConfig base;
  const double gain = base.system_gain_dn_per_e();
  // Saturation: the ADC's top code, (4095 + 1/2 - 64) / 7.28 = 554 e- at the preset, before
  // the 4500 e- full well.
  const double saturation_e =
      std::min(base.full_well_e, (base.adc_max_dn() + 0.5 - base.black_level_dn) / gain);
  const double white_e = base.quantum_efficiency * PhotonsPerPixel(base, 1.0);
  RandomStream stream(16, "camera");
  const Moments dark = RawMoments(LowLightCamera(base).Apply(Uniform(0, 200, 200), stream).raw_dn);
  std::vector<double> electrons, means, variances;
  for (int i = 1; i <= 12; ++i) {
    // 12 levels from 6 % to 72 % of saturation, where EMVA fits the PTC.
    CameraNoiseConfig config = base;
    config.illuminance_scale = 0.06 * i * saturation_e / white_e;
    const Moments m =
        RawMoments(LowLightCamera(config).Apply(Uniform(255, 200, 200), stream).raw_dn);
    electrons.push_back(config.quantum_efficiency * PhotonsPerPixel(config, 1.0));
    means.push_back(m.mean - dark.mean);
    variances.push_back(m.variance - dark.variance);
  }
  const auto fit = [](const std::vector<double>& x, const std::vector<double>& y) {
    const int n = static_cast<int>(x.size());
    double sx = 0, sy = 0, sxx = 0, sxy = 0;
    for (int i = 0; i < n; ++i) {
      sx += x[i];
      sy += y[i];
      sxx += x[i] * x[i];
      sxy += x[i] * y[i];
    }
    const double slope = (n * sxy - sx * sy) / (n * sxx - sx * sx);
    return std::pair{slope, (sy - slope * sx) / n};
  };
  // 120000 values per level: each variance carries 0.4 % of sampling error, the fitted slope
  // well under 1 %; 2 % is the bound.
  const auto [ptc_slope, ptc_offset] = fit(means, variances);
  std::printf("photon transfer: slope %.4f DN/e- (K = %.4f)\n", ptc_slope, gain);
  EXPECT_NEAR(ptc_slope, gain, 0.02 * gain);
  // Linearity: the mean above dark against the electrons is a line through the data to 1 %.
  const auto [response, response_offset] = fit(electrons, means);
  double worst = 0.0;
  for (std::size_t i = 0; i < means.size(); ++i) {
    const double line = response * electrons[i] + response_offset;
    worst = std::max(worst, std::abs(means[i] - line) / line);
  }
  std::printf("linearity: response %.4f DN/e-, worst deviation %.3f %%\n", response, 100 * worst);
  EXPECT_LT(worst, 0.01);
  EXPECT_NEAR(response, gain, 0.01 * gain);
  // The knee where the model puts it: below saturation the top code is rare, above it every
  // value reads it and the variance collapses.
  for (const double fraction : {0.85, 1.15}) {
    CameraNoiseConfig config = base;
    config.illuminance_scale = fraction * saturation_e / white_e;
    const CameraImage image = LowLightCamera(config).Apply(Uniform(255, 200, 200), stream);
    const double at_top = cv::countNonZero(image.raw_dn.reshape(1) == base.adc_max_dn()) /
                          static_cast<double>(image.raw_dn.total() * 3);
    std::printf("at %.2f of saturation: %.4f of values at the top code\n", fraction, at_top);
    // 0.85: the top is (0.15 * 554 e-) / sqrt(471 + 6.9) e- = 3.8 sd away (p < 1e-4);
    // 1.15: 3.8 sd below the signal.
    if (fraction < 1.0) {
      EXPECT_LT(at_top, 1e-3);
    } else {
      EXPECT_GT(at_top, 0.999);
    }
  }
}

// Near black every output code that the signal can reach occurs: the output curve is applied
// to the 12-bit raw signal, and the sRGB curve's steepest slope near black (12.92) maps one DN
// to 0.8 codes. An 8-bit ADC followed by the same curve leaves codes 1 to 12 empty.
TEST(LowLightCameraTest, NoOutputCodeNearBlackIsEmpty) {
  cv::Mat ramp(240, 256, CV_8UC3);
  for (int c = 0; c < ramp.cols; ++c) ramp.col(c).setTo(cv::Scalar(c, c, c));
  const auto histogram = [&ramp](const CameraNoiseConfig& config) {
    RandomStream stream(17, "camera");
    const cv::Mat shown = LowLightCamera(config).Apply(ramp, stream).bgr.reshape(1);
    std::vector<int> counts(256, 0);
    for (auto it = shown.begin<std::uint8_t>(); it != shown.end<std::uint8_t>(); ++it) ++counts[*it];
    return counts;
  };
  CameraNoiseConfig dim;
  dim.illuminance_scale = 0.05;  // 0 to 27 photo-electrons across the ramp
  const std::vector<int> counts = histogram(dim);
  int brightest = 255;
  while (counts[brightest] == 0) --brightest;
  std::printf("12-bit ADC: output codes 0 to %d\n", brightest);
  ASSERT_GT(brightest, 40);
  for (int code = 0; code <= 40; ++code) EXPECT_GT(counts[code], 0) << "code " << code;

  CameraNoiseConfig eight_bit = dim;
  eight_bit.adc_bits = 8;
  eight_bit.black_level_dn = 4.0;
  eight_bit.conversion_gain_dn_per_e = 255.0 / 4500.0;
  const std::vector<int> old_counts = histogram(eight_bit);
  for (int code = 1; code <= 12; ++code) EXPECT_EQ(old_counts[code], 0) << "code " << code;
  EXPECT_GT(old_counts[13], 0);
}

TEST(LowLightCameraTest, LightLevelAndIlluminanceScaleAreTheSameFactor) {
  CameraNoiseConfig scaled;
  scaled.illuminance_scale = 0.1;
  const LowLightCamera by_illuminance(scaled);
  const LowLightCamera by_light(CameraNoiseConfig{}, 0.1);
  for (const int code : {0, 30, 128, 255}) {
    for (int dn = 0; dn <= scaled.adc_max_dn(); dn += 7) {
      ASSERT_EQ(by_illuminance.OutputProbability(code, dn), by_light.OutputProbability(code, dn));
    }
  }
  EXPECT_THROW(LowLightCamera(CameraNoiseConfig{}, -1.0), std::invalid_argument);
}

TEST(LowLightCameraTest, SameSeedIsByteIdenticalAndAnotherStreamDiffers) {
  cv::Mat render(48, 64, CV_8UC3);
  RandomStream pattern(1, "pattern");
  for (auto it = render.begin<cv::Vec3b>(); it != render.end<cv::Vec3b>(); ++it) {
    for (int ch = 0; ch < 3; ++ch) (*it)[ch] = static_cast<std::uint8_t>(pattern.NextU64() & 0xFF);
  }
  const LowLightCamera camera(CameraNoiseConfig{});
  RandomStream a(5, "camera"), b(5, "camera"), c(5, "camera_2");
  const CameraImage ia = camera.Apply(render, a), ib = camera.Apply(render, b),
                    ic = camera.Apply(render, c);
  EXPECT_TRUE(SameBytes(ia.raw_dn, ib.raw_dn));
  EXPECT_TRUE(SameBytes(ia.bgr, ib.bgr));
  EXPECT_FALSE(SameBytes(ia.raw_dn, ic.raw_dn));
}

TEST(LowLightCameraTest, TheShownImageAloneIsApplysShownImage) {
  // An odd number of values per row (3 x 65), so that the last draw of each row is single.
  cv::Mat render(47, 65, CV_8UC3);
  RandomStream pattern(2, "pattern");
  for (auto it = render.begin<cv::Vec3b>(); it != render.end<cv::Vec3b>(); ++it) {
    for (int ch = 0; ch < 3; ++ch) (*it)[ch] = static_cast<std::uint8_t>(pattern.NextU64() & 0xFF);
  }
  const LowLightCamera camera(CameraNoiseConfig{}, 0.3);
  RandomStream a(9, "camera"), b(9, "camera");
  const CameraImage full = camera.Apply(render, a);
  cv::Mat shown;
  camera.ApplyShown(render, b, shown);
  EXPECT_TRUE(SameBytes(full.bgr, shown));
  EXPECT_EQ(a.NextU64(), b.NextU64());  // the stream is left at the same place
}

TEST(LowLightCameraTest, RejectsAnImageThatIsNotBgr8) {
  const LowLightCamera camera(CameraNoiseConfig{});
  RandomStream stream(1, "camera");
  EXPECT_THROW(camera.Apply(cv::Mat(4, 4, CV_32FC1), stream), std::invalid_argument);
  cv::Mat shown;
  EXPECT_THROW(camera.ApplyShown(cv::Mat(4, 4, CV_32FC1), stream, shown), std::invalid_argument);
}

TEST(LowLightCameraTest, RejectsAnInvalidConfig) {
  CameraNoiseConfig config;
  config.quantum_efficiency = 1.5;
  EXPECT_THROW(LowLightCamera{config}, ConfigError);
}

}  // namespace
}  // namespace dve
