#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <string_view>

/// Deterministic random numbers for the harness.
///
/// A run has one root seed. Every consumer of randomness (IMU noise, depth noise, camera noise,
/// initial perturbation, ...) owns a RandomStream named after it; its seed is a hash of
/// (root seed, name), so adding a stream or creating streams in another order never changes the
/// numbers another stream draws. The engine (xoshiro256**) and the samplers are the project's
/// own, so the same seed gives the same numbers with any standard library.
namespace dve {

class RandomStream {
 public:
  RandomStream(std::uint64_t root_seed, std::string_view name);

  /// Next raw 64-bit output of the engine (inline: per-pixel noise draws millions a frame).
  std::uint64_t NextU64() {
    const std::uint64_t result = RotateLeft(state_[1] * 5, 7) * 9;
    const std::uint64_t t = state_[1] << 17;
    state_[2] ^= state_[0];
    state_[3] ^= state_[1];
    state_[1] ^= state_[2];
    state_[0] ^= state_[3];
    state_[2] ^= t;
    state_[3] = RotateLeft(state_[3], 45);
    return result;
  }
  /// Uniform on [0, 1), 53 random bits.
  double Uniform01();
  /// Uniform on [lo, hi).
  double Uniform(double lo, double hi);
  /// Standard normal (Box-Muller; the second value of each pair is kept for the next call).
  double Normal();
  /// Normal with the given mean and standard deviation.
  double Normal(double mean, double sigma) { return mean + sigma * Normal(); }
  /// Poisson-distributed count with the given mean (>= 0): multiplication method below a mean
  /// of 10, Hormann's transformed rejection (PTRS) above.
  std::int64_t Poisson(double mean);

  /// The derived seed of this stream, for provenance records.
  std::uint64_t seed() const { return seed_; }
  const std::string& name() const { return name_; }
  /// The engine's state, for code that runs several engines side by side (FourLaneStream).
  const std::array<std::uint64_t, 4>& engine_state() const { return state_; }

 private:
  static std::uint64_t RotateLeft(std::uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }

  std::string name_;
  std::uint64_t seed_;
  std::array<std::uint64_t, 4> state_;
  bool has_spare_normal_ = false;
  double spare_normal_ = 0.0;
};

/// The seed of the stream `name` under `root_seed` (SplitMix64 over the FNV-1a hash of name).
std::uint64_t DeriveStreamSeed(std::uint64_t root_seed, std::string_view name);

}  // namespace dve
