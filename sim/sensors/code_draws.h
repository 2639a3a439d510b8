#pragma once

#include <array>
#include <cstdint>

/// Draws of 8-bit codes from alias tables, one table per input byte, eight codes at a time: the
/// camera model's inner loop (LowLightCamera, stage 1). With AVX2 the eight are one vector each
/// step; without it, scalar code does the same integer arithmetic, so both give the same bits.
namespace dve {

/// An alias table over at most 256 consecutive 8-bit codes, in one 32-bit word so that a vector
/// holds eight: bits 0-15 the offset of its first entry, bits 16-23 its size (the support) minus
/// one, bits 24-31 the first code.
using PackedCodeTable = std::uint32_t;
/// Packs a table; throws std::invalid_argument when a field does not fit.
PackedCodeTable PackCodeTable(std::uint32_t entry_offset, std::uint32_t support,
                              std::uint32_t first_code);

/// Four xoshiro256** engines side by side, stepped together: each step gives four 64-bit words,
/// which are the 32-bit draws of eight codes (code 2 l from the low half of lane l's word, code
/// 2 l + 1 from the high half).
struct FourLaneStream {
  /// The lanes' engines are those of RandomStream(seed, "lane 0") .. (seed, "lane 3").
  explicit FourLaneStream(std::uint64_t seed);
  /// Word w of lane l at 4 w + l (an AVX2 vector per word).
  std::array<std::uint64_t, 16> state;
};

/// Which implementation DrawCodes uses (the choice changes no output; tests compare them).
enum class CodeDrawPath { kFastest, kScalar };

/// For i in [0, n): out[i] = a draw from table tables[in[i]], whose entries are
/// `entries`[offset ..] (keep fraction of 2^20 << 12 | alias index), from 32 random bits r of
/// `lanes`: the entry is floor(r support / 2^32), the coin the low 32 bits of r support
/// (compared at 20 bits). A call takes ceil(n / 8) steps of `lanes`.
void DrawCodes(const std::uint8_t* in, int n, const PackedCodeTable* tables,
               const std::uint32_t* entries, FourLaneStream& lanes, std::uint8_t* out,
               CodeDrawPath path = CodeDrawPath::kFastest);

}  // namespace dve
