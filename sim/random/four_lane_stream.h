#pragma once

#include <array>
#include <cstddef>
#include <cstdint>

/// Four xoshiro256** engines side by side, stepped together, for per-pixel draws that run in
/// vector registers (AVX2: one 64-bit lane per engine). Scalar code steps them the same way,
/// so a result does not depend on whether the processor has AVX2.
namespace dve {

struct FourLaneStream {
  static constexpr int kLanes = 4;

  /// The lanes' engines are those of RandomStream(seed, "lane 0") .. (seed, "lane 3").
  explicit FourLaneStream(std::uint64_t seed);

  /// One step of every lane (RandomStream::NextU64 in each): words[l] is lane l's output.
  void Step(std::uint64_t (&words)[kLanes]);

  /// Word w of lane l at 4 w + l (an AVX2 vector per word).
  std::array<std::uint64_t, 16> state;
};

/// Fills out[0 .. count) with the lanes' outputs, step after step, lane 0 first in each: a call
/// takes ceil(count / 4) steps (the outputs of a last, partial step beyond `count` are dropped).
void FillFromLanes(FourLaneStream& lanes, std::uint64_t* out, std::size_t count);

}  // namespace dve
