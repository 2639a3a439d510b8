#include "sim/sensors/low_light_camera.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace dve {
namespace {

// The Poisson pmf is evaluated over mean +- (7 sqrt(mean) + 12) and the read noise over
// +- 7 sigma: the mass left outside is below 1e-11, under the 2^-20 resolution of the alias
// tables' coins.
constexpr double kPoissonSpan = 7.0;
constexpr double kPoissonMargin = 12.0;
constexpr double kGaussSpan = 7.0;
double NormalCdf(double x) { return 0.5 * std::erfc(-x / std::sqrt(2.0)); }

/// Adds `mass` to pmf for electrons `electrons` read out with Gaussian noise of `sigma_dn`,
/// offset, rounded and clipped to [0, max_dn].
void SpreadOverDn(double mass, double electrons, double gain, double sigma_dn, double offset,
                  int max_dn, std::vector<double>& pmf) {
  const double centre = offset + gain * electrons;
  if (sigma_dn < 1e-9) {
    const int dn = static_cast<int>(std::clamp(std::floor(centre + 0.5), 0.0, double(max_dn)));
    pmf[dn] += mass;
    return;
  }
  const int lo = static_cast<int>(std::clamp(std::floor(centre - kGaussSpan * sigma_dn), 0.0,
                                             double(max_dn)));
  const int hi = static_cast<int>(std::clamp(std::ceil(centre + kGaussSpan * sigma_dn), 0.0,
                                             double(max_dn)));
  double below = lo == 0 ? 0.0 : NormalCdf((lo - 0.5 - centre) / sigma_dn);
  for (int dn = lo; dn <= hi; ++dn) {
    const double above = dn == max_dn ? 1.0 : NormalCdf((dn + 0.5 - centre) / sigma_dn);
    pmf[dn] += mass * (above - below);
    below = above;
  }
}

/// Exact distribution of the raw DN for a pixel with `mean_electrons` expected electrons
/// (photo-electrons plus dark current; their sum is Poisson).
std::vector<double> RawDnDistribution(const CameraNoiseConfig& c, double mean_electrons) {
  const int max_dn = c.adc_max_dn();
  const double gain = c.system_gain_dn_per_e();
  const double sigma_dn = gain * c.read_noise_e;
  std::vector<double> pmf(max_dn + 1, 0.0);
  if (mean_electrons <= 0.0) {
    SpreadOverDn(1.0, 0.0, gain, sigma_dn, c.black_level_dn, max_dn, pmf);
    return pmf;
  }
  const double spread = kPoissonSpan * std::sqrt(mean_electrons) + kPoissonMargin;
  const auto k_lo = static_cast<std::int64_t>(std::max(0.0, std::floor(mean_electrons - spread)));
  const auto k_hi = static_cast<std::int64_t>(std::ceil(mean_electrons + spread));
  // Beyond this many electrons every read-out lands on the ADC's top code.
  const double top_electrons =
      (max_dn + 0.5 - c.black_level_dn + kGaussSpan * sigma_dn) / gain;
  const double log_mean = std::log(mean_electrons);
  double spread_so_far = 0.0;
  for (std::int64_t k = k_lo; k <= k_hi; ++k) {
    const double electrons = std::min(double(k), c.full_well_e);
    if (double(k) >= c.full_well_e || electrons >= top_electrons) {
      // Every larger count reads out like this one (full well or ADC top): give it the rest.
      SpreadOverDn(std::max(0.0, 1.0 - spread_so_far), electrons, gain, sigma_dn,
                   c.black_level_dn, max_dn, pmf);
      spread_so_far = 1.0;
      break;
    }
    const double mass =
        std::exp(double(k) * log_mean - mean_electrons - std::lgamma(double(k) + 1.0));
    SpreadOverDn(mass, electrons, gain, sigma_dn, c.black_level_dn, max_dn, pmf);
    spread_so_far += mass;
  }
  double total = 0.0;
  for (const double p : pmf) total += p;
  for (double& p : pmf) p /= total;
  return pmf;
}

}  // namespace

double SrgbToLinear(double encoded) {
  return encoded <= 0.04045 ? encoded / 12.92 : std::pow((encoded + 0.055) / 1.055, 2.4);
}

double LinearToSrgb(double linear) {
  return linear <= 0.0031308 ? 12.92 * linear : 1.055 * std::pow(linear, 1.0 / 2.4) - 0.055;
}

double PhotonsPerPixel(const CameraNoiseConfig& c, double render_value, double light_level) {
  return render_value * light_level * c.illuminance_scale * c.white_photon_rate_per_s *
         c.exposure_s;
}

EmvaPrediction PredictEmva(const CameraNoiseConfig& c, double photons) {
  const double gain = c.system_gain_dn_per_e();
  const double signal_e = c.quantum_efficiency * photons;
  const double dark_e = c.dark_current_e_per_s * c.exposure_s;
  const double dark_variance_e2 = c.read_noise_e * c.read_noise_e + dark_e;
  EmvaPrediction p;
  p.mean_dn = c.black_level_dn + gain * (signal_e + dark_e);
  p.variance_dn2 = gain * gain * (dark_variance_e2 + signal_e) + 1.0 / 12.0;
  p.snr = signal_e / std::sqrt(dark_variance_e2 + 1.0 / (12.0 * gain * gain) + signal_e);
  return p;
}

LowLightCamera::LowLightCamera(const CameraNoiseConfig& config, double light_level)
    : config_(config), light_level_(light_level) {
  config_.Validate();
  if (!(light_level >= 0.0 && std::isfinite(light_level))) {
    throw std::invalid_argument("LowLightCamera: the light level must be finite and >= 0, got " +
                                std::to_string(light_level));
  }
  // The output curve: raw DN -> shown code.
  const int max_dn = config_.adc_max_dn();
  std::vector<std::uint8_t> output_curve(max_dn + 1);
  const bool srgb = config_.output_gamma == "srgb";
  for (int dn = 0; dn <= max_dn; ++dn) {
    const double x = std::clamp((dn - config_.black_level_dn) / (max_dn - config_.black_level_dn),
                                0.0, 1.0);
    output_curve[dn] = static_cast<std::uint8_t>(std::lround(255.0 * (srgb ? LinearToSrgb(x) : x)));
  }
  const double dark_e = config_.dark_current_e_per_s * config_.exposure_s;
  for (int code = 0; code < 256; ++code) {
    const double photons = PhotonsPerPixel(config_, code / 255.0, light_level_);
    const std::vector<double> pmf =
        RawDnDistribution(config_, config_.quantum_efficiency * photons + dark_e);
    // Support: from the first to the last DN with non-zero probability.
    int first = 0;
    while (pmf[first] == 0.0) ++first;
    int last = static_cast<int>(pmf.size()) - 1;
    while (pmf[last] == 0.0) --last;
    dn_distributions_[code] = {static_cast<std::uint32_t>(probability_.size()),
                               static_cast<std::uint32_t>(last - first + 1),
                               static_cast<std::uint32_t>(first)};
    probability_.insert(probability_.end(), pmf.begin() + first, pmf.begin() + last + 1);

    // Stage 1: the shown code (the output curve is monotonic, so each code's DN are a run).
    const int first_shown = output_curve[first], last_shown = output_curve[last];
    std::vector<double> shown_pmf(kCodeTableSize, 0.0);
    for (int dn = first; dn <= last; ++dn) shown_pmf[output_curve[dn]] += pmf[dn];
    AppendCodeAliasTable(shown_pmf, shown_tables_);
    first_shown_[code] = static_cast<std::uint8_t>(first_shown);
    // Stage 2: the DN given each shown code (a code no DN reaches has probability 0 and is never
    // drawn; it gets a table of one value all the same).
    dn_table_base_[code] = static_cast<std::uint32_t>(dn_tables_.size());
    int dn = first;
    for (int shown = first_shown; shown <= last_shown; ++shown) {
      const int run_start = dn;
      std::vector<double> given;
      for (; dn <= last && output_curve[dn] == shown; ++dn) given.push_back(pmf[dn]);
      if (given.empty()) given.push_back(1.0);
      dn_tables_.push_back(
          AppendAliasTable(given, static_cast<std::uint32_t>(run_start), dn_entries_));
    }
  }
}

LowLightCamera::AliasTable LowLightCamera::AppendAliasTable(const std::vector<double>& pmf,
                                                            std::uint32_t first,
                                                            std::vector<AliasEntry>& entries) {
  const AliasTable table{static_cast<std::uint32_t>(entries.size()),
                         static_cast<std::uint32_t>(pmf.size()), first};
  for (const AliasSplit& entry : BuildAliasTable(pmf)) {
    entries.push_back(entry.keep << 12 | entry.alias);
  }
  return table;
}

double LowLightCamera::OutputProbability(int code, int dn) const {
  const DnDistribution& d = dn_distributions_.at(code);
  const int i = dn - static_cast<int>(d.first_dn);
  if (i < 0 || i >= static_cast<int>(d.support)) return 0.0;
  return probability_[d.offset + i];
}

CameraImage LowLightCamera::Apply(const cv::Mat& rendered_bgr, RandomStream& stream) const {
  CameraImage out;
  Apply(rendered_bgr, stream, out);
  return out;
}

void LowLightCamera::Apply(const cv::Mat& rendered_bgr, RandomStream& stream,
                           CameraImage& out) const {
  Draw(rendered_bgr, stream, &out.raw_dn, out.bgr);
}

void LowLightCamera::ApplyShown(const cv::Mat& rendered_bgr, RandomStream& stream,
                                cv::Mat& bgr) const {
  Draw(rendered_bgr, stream, nullptr, bgr);
}

void LowLightCamera::Draw(const cv::Mat& rendered_bgr, RandomStream& stream, cv::Mat* raw_dn,
                          cv::Mat& bgr) const {
  if (rendered_bgr.type() != CV_8UC3) {
    throw std::invalid_argument("LowLightCamera::Apply: the render must be CV_8UC3 (BGR), got type " +
                                std::to_string(rendered_bgr.type()));
  }
  if (raw_dn != nullptr) raw_dn->create(rendered_bgr.size(), CV_16UC3);
  bgr.create(rendered_bgr.size(), CV_8UC3);
  const int values_per_row = rendered_bgr.cols * 3;
  // The frame's first word seeds the DN draws (stage 2), whether or not they are made, its
  // second the shown codes' (stage 1).
  RandomStream dn_stream(stream.NextU64(), "raw_dn");
  FourLaneStream shown_lanes(stream.NextU64());
  const AliasEntry* dn_entries = dn_entries_.data();
  // The DN of render value `code` shown as `shown`, from 32 random bits (as DrawCodes draws).
  const auto draw_dn = [&](std::uint8_t code, std::uint8_t shown, std::uint32_t bits) {
    const AliasTable& table =
        dn_tables_[dn_table_base_[code] + shown - first_shown_[code]];
    const std::uint64_t scaled = static_cast<std::uint64_t>(bits) * table.support;
    const auto i = static_cast<std::uint32_t>(scaled >> 32);
    const AliasEntry entry = dn_entries[table.entry_offset + i];
    const bool keep = (static_cast<std::uint32_t>(scaled) >> 12) < (entry >> 12);
    return static_cast<std::uint16_t>(table.first + (keep ? i : entry & 0xFFFu));
  };
  for (int row = 0; row < rendered_bgr.rows; ++row) {
    const std::uint8_t* in = rendered_bgr.ptr<std::uint8_t>(row);
    std::uint8_t* shown = bgr.ptr<std::uint8_t>(row);
    DrawCodes(in, values_per_row, shown_tables_.data(), shown_lanes, shown);
    if (raw_dn == nullptr) continue;
    std::uint16_t* raw = raw_dn->ptr<std::uint16_t>(row);
    for (int i = 0; i < values_per_row; i += 2) {
      const std::uint64_t bits = dn_stream.NextU64();
      raw[i] = draw_dn(in[i], shown[i], static_cast<std::uint32_t>(bits));
      if (i + 1 < values_per_row) {
        raw[i + 1] = draw_dn(in[i + 1], shown[i + 1], static_cast<std::uint32_t>(bits >> 32));
      }
    }
  }
}

}  // namespace dve
