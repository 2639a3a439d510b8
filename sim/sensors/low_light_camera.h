#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include <opencv2/core/mat.hpp>

#include "sim/random/random_stream.h"
#include "sim/scenario/camera_noise_config.h"
#include "sim/sensors/code_draws.h"

/// Low-light colour camera: the EMVA 1288 linear sensor model applied to a rendered image.
namespace dve {

/// sRGB transfer functions (IEC 61966-2-1) on [0, 1].
double SrgbToLinear(double encoded);
double LinearToSrgb(double linear);

/// Mean photons per pixel and exposure, mu_p, for a render value in [0, 1] (linear in the
/// light) under a scene light level `light_level` (world.lighting.light_scale).
double PhotonsPerPixel(const CameraNoiseConfig& config, double render_value,
                       double light_level = 1.0);

/// What EMVA 1288's linear model predicts for the raw output of one pixel receiving `photons`
/// (mu_p) per exposure, below saturation and clipping.
struct EmvaPrediction {
  double mean_dn = 0.0;       ///< mu_y = black level + K (eta mu_p + mu_I t) [DN]
  double variance_dn2 = 0.0;  ///< sigma_y^2 = K^2 (sigma_d0^2 + mu_I t + eta mu_p) + 1/12 [DN^2]
  /// SNR = eta mu_p / sqrt(sigma_d0^2 + mu_I t + 1/(12 K^2) + eta mu_p)
  double snr = 0.0;
};
EmvaPrediction PredictEmva(const CameraNoiseConfig& config, double photons);

/// One simulated exposure.
struct CameraImage {
  /// CV_16UC3, the ADC output y [DN] per channel, black level included (what EMVA 1288
  /// describes); same size and BGR channel order as the render.
  cv::Mat raw_dn;
  /// CV_8UC3 BGR, what the estimator sees: black level subtracted, scaled to the ADC's full
  /// range and encoded by output_gamma.
  cv::Mat bgr;
};

/// The camera model for one configuration. Construction computes, for each of the 256 possible
/// values of an 8-bit render, the exact distribution of the ADC output (Poisson photo-electrons
/// and dark current, Gaussian read noise, full-well clip, gain, offset, rounding and ADC clip),
/// and from it two stages of alias tables:
///   1. the distribution of the shown 8-bit code (the output curve of the DN), per render value;
///   2. the distribution of the DN given the shown code, per render value and shown code.
/// A frame takes two words of `stream`. The second seeds the shown codes' draws, eight values
/// at a time (DrawCodes: a table over all 256 codes per render value, 256 kB in all, so that
/// an entry comes from the random bits without a table size to scale by). The first seeds
/// Apply's DN draws (32 random bits r a value: the entry floor(r n / 2^32) of the table's n, the
/// low 32 bits of r n the coin, compared at 20 bits); ApplyShown takes it too but draws no DN,
/// so both leave `stream` at the same place and show the same image. All three channels share
/// the sensor constants. Apply is a pure function of (render, config, stream).
class LowLightCamera {
 public:
  /// `light_level`: the scene light factor the render leaves out (OnboardCamera::light_level).
  /// Throws ConfigError when `config` is invalid, std::invalid_argument for a negative level.
  explicit LowLightCamera(const CameraNoiseConfig& config, double light_level = 1.0);

  /// `rendered_bgr`: CV_8UC3 render, linear in the light, without the light level.
  /// Throws std::invalid_argument for any other image type.
  CameraImage Apply(const cv::Mat& rendered_bgr, RandomStream& stream) const;
  /// The same, writing into `out`, whose buffers are reused when they already have the right
  /// size and type: a loop that keeps them saves an allocation per frame.
  void Apply(const cv::Mat& rendered_bgr, RandomStream& stream, CameraImage& out) const;
  /// The 8-bit image alone (CameraImage::bgr), which is all the loop needs: the same draws in
  /// the same order, so it is identical to Apply's `bgr`, without writing the 16-bit raw image.
  void ApplyShown(const cv::Mat& rendered_bgr, RandomStream& stream, cv::Mat& bgr) const;

  /// Probability of raw output `dn` for render value `code` (what the tables hold), for tests.
  double OutputProbability(int code, int dn) const;

  const CameraNoiseConfig& config() const { return config_; }
  double light_level() const { return light_level_; }

 private:
  /// Alias method (BuildAliasTable): with entry i picked uniformly, output first + i if the
  /// coin is below keep, else first + alias. Packed as keep (a fraction of 2^20) << 12 | alias:
  /// the support of a 12-bit ADC has at most 4096 values.
  using AliasEntry = std::uint32_t;
  struct AliasTable {
    std::uint32_t entry_offset = 0;  ///< its first entry in dn_entries_
    std::uint32_t support = 0;       ///< the values from `first` on, the table's size
    std::uint32_t first = 0;         ///< smallest value with non-zero probability
  };
  /// P(DN) of one render value: DN first_dn .. first_dn + support - 1 at offset in probability_.
  struct DnDistribution {
    std::uint32_t offset = 0;
    std::uint32_t support = 0;
    std::uint32_t first_dn = 0;
  };
  /// Appends to `entries` the alias table of `pmf` over first .. first + pmf.size() - 1
  /// (normalised here).
  static AliasTable AppendAliasTable(const std::vector<double>& pmf, std::uint32_t first,
                                     std::vector<AliasEntry>& entries);
  /// Apply's draws into `bgr` and, when `raw_dn` is not null, the raw image.
  void Draw(const cv::Mat& rendered_bgr, RandomStream& stream, cv::Mat* raw_dn,
            cv::Mat& bgr) const;

  CameraNoiseConfig config_;
  double light_level_ = 1.0;
  std::array<DnDistribution, 256> dn_distributions_{};
  std::vector<double> probability_;          ///< P(DN) over each render value's support
  /// Stage 1: per render value, a table over all shown codes (DrawCodes' layout), and the
  /// smallest shown code it can give.
  std::vector<CodeAliasEntry> shown_tables_;
  std::array<std::uint8_t, 256> first_shown_{};
  /// Stage 2: the table of (render value v, shown code o) is dn_tables_[dn_table_base_[v] + o -
  /// first_shown_[v]], its entries in dn_entries_.
  std::vector<AliasTable> dn_tables_;
  std::array<std::uint32_t, 256> dn_table_base_{};
  std::vector<AliasEntry> dn_entries_;
};

}  // namespace dve
