#pragma once

#include <cstdint>
#include <vector>

#include "sim/random/four_lane_stream.h"

/// Draws of 8-bit codes from alias tables, one table per input byte, eight codes at a time: the
/// camera model's inner loop (LowLightCamera, stage 1). With AVX2 the eight are one vector each
/// step; without it, scalar code does the same integer arithmetic, so both give the same bits.
namespace dve {

/// Entry i of an alias table (Vose's method) over n values: value i with probability
/// keep / 2^20, else value `alias`.
struct AliasSplit {
  std::uint32_t keep = 0;  ///< < 2^20: a 20-bit coin below it keeps i
  std::uint32_t alias = 0;
};
/// The alias table of `pmf` (normalised here). A value of probability 0 is never drawn; a pmf
/// of zeros gives every value the same probability. Throws std::invalid_argument when empty.
std::vector<AliasSplit> BuildAliasTable(const std::vector<double>& pmf);

/// One entry of an alias table over all 256 codes: keep << 8 | alias. Entry i gives code i
/// with probability keep / 2^20 (keep < 2^20), else code `alias`.
using CodeAliasEntry = std::uint32_t;
/// Codes per table, and entries: every table spans all 8-bit codes, so that an entry is found
/// from the random bits alone (no table size to scale by).
constexpr int kCodeTableSize = 256;

/// The alias table of `pmf` over the codes 0 .. 255 (BuildAliasTable), appended to `tables`.
/// Throws std::invalid_argument for a pmf of another size.
void AppendCodeAliasTable(const std::vector<double>& pmf, std::vector<CodeAliasEntry>& tables);

/// Which implementation DrawCodes uses (the choice changes no output; tests compare them).
enum class CodeDrawPath { kFastest, kScalar };

/// For i in [0, n): out[i] = a draw from table in[i] of `tables` (its entries at
/// kCodeTableSize in[i] ..), from 32 random bits r of `lanes`: entry r >> 24, coin the low 20
/// bits of r. Each step of `lanes` gives eight codes (code 2 l of the step from the low half of
/// lane l's output, code 2 l + 1 from the high half); a call takes ceil(n / 8) steps.
void DrawCodes(const std::uint8_t* in, int n, const CodeAliasEntry* tables,
               FourLaneStream& lanes, std::uint8_t* out,
               CodeDrawPath path = CodeDrawPath::kFastest);

}  // namespace dve
