#include "sim/random/random_stream.h"

#include <cmath>
#include <stdexcept>

namespace dve {
namespace {

constexpr double kTwoPi = 6.283185307179586476925286766559;

std::uint64_t SplitMix64(std::uint64_t& x) {
  std::uint64_t z = (x += 0x9e3779b97f4a7c15ULL);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

std::uint64_t Fnv1a64(std::string_view text) {
  std::uint64_t hash = 0xcbf29ce484222325ULL;
  for (const char c : text) {
    hash ^= static_cast<unsigned char>(c);
    hash *= 0x100000001b3ULL;
  }
  return hash;
}

}  // namespace

std::uint64_t DeriveStreamSeed(std::uint64_t root_seed, std::string_view name) {
  std::uint64_t mix = root_seed;
  const std::uint64_t scrambled_root = SplitMix64(mix);
  std::uint64_t combined = scrambled_root ^ Fnv1a64(name);
  return SplitMix64(combined);
}

RandomStream::RandomStream(std::uint64_t root_seed, std::string_view name)
    : name_(name), seed_(DeriveStreamSeed(root_seed, name)) {
  // xoshiro's state is filled from SplitMix64, as its authors recommend; it is never all zero.
  std::uint64_t x = seed_;
  for (auto& word : state_) word = SplitMix64(x);
}

double RandomStream::Uniform01() {
  return static_cast<double>(NextU64() >> 11) * 0x1.0p-53;
}

double RandomStream::Uniform(double lo, double hi) { return lo + (hi - lo) * Uniform01(); }

double RandomStream::Normal() {
  if (has_spare_normal_) {
    has_spare_normal_ = false;
    return spare_normal_;
  }
  // 1 - U lies in (0, 1], so the logarithm is finite.
  const double radius = std::sqrt(-2.0 * std::log(1.0 - Uniform01()));
  const double angle = kTwoPi * Uniform01();
  spare_normal_ = radius * std::sin(angle);
  has_spare_normal_ = true;
  return radius * std::cos(angle);
}

std::int64_t RandomStream::Poisson(double mean) {
  if (!(mean >= 0.0) || !std::isfinite(mean)) {
    throw std::invalid_argument("RandomStream::Poisson: mean must be finite and >= 0");
  }
  if (mean == 0.0) return 0;
  if (mean < 10.0) {
    // Multiply uniforms until the product falls below exp(-mean).
    const double limit = std::exp(-mean);
    std::int64_t count = 0;
    double product = Uniform01();
    while (product > limit) {
      ++count;
      product *= Uniform01();
    }
    return count;
  }
  // PTRS: W. Hormann, "The transformed rejection method for generating Poisson random
  // variables", Insurance: Mathematics and Economics 12 (1993).
  const double sqrt_mean = std::sqrt(mean);
  const double log_mean = std::log(mean);
  const double b = 0.931 + 2.53 * sqrt_mean;
  const double a = -0.059 + 0.02483 * b;
  const double inv_alpha = 1.1239 + 1.1328 / (b - 3.4);
  const double v_r = 0.9277 - 3.6224 / (b - 2.0);
  while (true) {
    const double u = Uniform01() - 0.5;
    const double v = Uniform01();
    const double us = 0.5 - std::fabs(u);
    const double k = std::floor((2.0 * a / us + b) * u + mean + 0.43);
    if (us >= 0.07 && v <= v_r) return static_cast<std::int64_t>(k);
    if (k < 0.0 || (us < 0.013 && v > us)) continue;
    if (std::log(v) + std::log(inv_alpha) - std::log(a / (us * us) + b) <=
        -mean + k * log_mean - std::lgamma(k + 1.0)) {
      return static_cast<std::int64_t>(k);
    }
  }
}

}  // namespace dve
