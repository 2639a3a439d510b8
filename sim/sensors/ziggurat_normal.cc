#include "sim/sensors/ziggurat_normal.h"

#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>

namespace dve {
namespace {

constexpr int kLayers = 256;
constexpr double kPi = 3.14159265358979323846;

double Density(double x) { return std::exp(-0.5 * x * x); }

/// Layer edges x[0..256] (x[0] is the virtual width of the base strip that includes the tail,
/// x[1] = r the tail start, x[256] = 0) and the density at each edge. Every layer has the same
/// area v; r is solved here by bisection so that the top layer closes exactly, rather than taken
/// from a table.
struct Ziggurat {
  std::array<double, kLayers + 1> x{};
  std::array<double, kLayers + 1> f{};
  double r = 0.0;

  // Builds the layers for tail start r; returns the mismatch of the top layer's area.
  double Build(double tail_start) {
    r = tail_start;
    const double area = r * Density(r) + std::sqrt(kPi / 2.0) * std::erfc(r / std::sqrt(2.0));
    x[0] = area / Density(r);
    x[1] = r;
    for (int i = 1; i < kLayers - 1; ++i) {
      const double fy = Density(x[i]) + area / x[i];
      if (fy >= 1.0) return -1.0;  // layers reached the peak too early: r is too small
      x[i + 1] = std::sqrt(-2.0 * std::log(fy));
    }
    x[kLayers] = 0.0;
    for (int i = 0; i <= kLayers; ++i) f[i] = Density(x[i]);
    f[0] = Density(r);
    return x[kLayers - 1] * (1.0 - Density(x[kLayers - 1])) - area;
  }

  Ziggurat() {
    // A tail start that is too small leaves too little area for the top layer (negative
    // mismatch), one that is too large leaves too much.
    double lo = 3.0;
    double hi = 4.5;
    for (int iteration = 0; iteration < 100; ++iteration) {
      const double mid = 0.5 * (lo + hi);
      (Build(mid) > 0.0 ? hi : lo) = mid;
    }
    Build(hi);
  }
};

const Ziggurat& Table() {
  static const Ziggurat table;
  return table;
}

// One attempt from the 64 random bits `bits`: the low 8 bits pick the layer, bit 8 the sign,
// the top 53 bits the position in the layer. Returns true with `x` set when it is accepted
// without further draws (98.5 % of attempts).
inline bool FastAttempt(const Ziggurat& z, std::uint64_t bits, double& x) {
  const int layer = static_cast<int>(bits & 0xFF);
  // Through int64: the top 53 bits convert exactly, and a signed conversion is one instruction.
  const double magnitude =
      static_cast<double>(static_cast<std::int64_t>(bits >> 11)) * 0x1.0p-53 * z.x[layer];
  // The sign goes in by flipping the IEEE sign bit: a branch on a random bit would be
  // mispredicted every other draw.
  std::uint64_t x_bits;
  std::memcpy(&x_bits, &magnitude, sizeof x_bits);
  x_bits ^= (bits & 0x100) << 55;
  std::memcpy(&x, &x_bits, sizeof x);
  return magnitude < z.x[layer + 1];  // inside the part of the layer under the curve
}

// The rare rest of an attempt that FastAttempt did not accept, then new attempts until one is.
double SlowDraw(const Ziggurat& z, std::uint64_t bits, RandomStream& stream) {
  while (true) {
    const int layer = static_cast<int>(bits & 0xFF);
    const double sign = (bits & 0x100) ? -1.0 : 1.0;
    const double x = static_cast<double>(static_cast<std::int64_t>(bits >> 11)) * 0x1.0p-53 *
                     z.x[layer];
    if (layer == 0) {
      // Tail beyond r (Marsaglia 1964): exponential proposals, accepted under the density.
      double tail = 0.0;
      double y = 0.0;
      do {
        tail = -std::log(1.0 - stream.Uniform01()) / z.r;
        y = -std::log(1.0 - stream.Uniform01());
      } while (2.0 * y < tail * tail);
      return sign * (z.r + tail);
    }
    // Wedge between the layer's rectangle and the curve.
    const double y = z.f[layer] + stream.Uniform01() * (z.f[layer + 1] - z.f[layer]);
    if (y < Density(x)) return sign * x;
    bits = stream.NextU64();
    double accepted = 0.0;
    if (FastAttempt(z, bits, accepted)) return accepted;
  }
}

inline double Draw(const Ziggurat& z, RandomStream& stream) {
  const std::uint64_t bits = stream.NextU64();
  double x = 0.0;
  return FastAttempt(z, bits, x) ? x : SlowDraw(z, bits, stream);
}

}  // namespace

double ZigguratTailStart() { return Table().r; }

double ZigguratNormal(RandomStream& stream) { return Draw(Table(), stream); }

void FillZigguratNormals(float* out, std::size_t count, RandomStream& stream) {
  const Ziggurat& z = Table();
  // Two draws per 64-bit word: each half keeps the layer (low 8 bits) and sign (bit 8) where
  // the 64-bit form has them and moves its top 23 bits to the top of the position field,
  // which is all the resolution a float can hold.
  const auto widen = [](std::uint32_t half) {
    return (static_cast<std::uint64_t>(half >> 9) << 41) | (half & 0x1FFu);
  };
  const auto draw = [&](std::uint64_t bits) {
    double x = 0.0;
    return static_cast<float>(FastAttempt(z, bits, x) ? x : SlowDraw(z, bits, stream));
  };
  std::size_t i = 0;
  for (; i + 1 < count; i += 2) {
    const std::uint64_t bits = stream.NextU64();
    out[i] = draw(widen(static_cast<std::uint32_t>(bits)));
    out[i + 1] = draw(widen(static_cast<std::uint32_t>(bits >> 32)));
  }
  if (i < count) out[i] = static_cast<float>(Draw(z, stream));
}

}  // namespace dve
