#include "sim/sensors/code_draws.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#if defined(__x86_64__)
#include "sim/random/four_lane_stream_avx2.h"
#endif

namespace dve {
namespace {

constexpr int kCodesPerStep = 2 * FourLaneStream::kLanes;
// The coin's 20 bits, and the largest keep fraction an entry holds (of 2^20): a coin is always
// below it except at 2^20 - 1, so entries that keep themselves have themselves as alias.
constexpr std::uint32_t kCoinMask = (1u << 20) - 1;
constexpr std::uint32_t kKeepAll = kCoinMask;

/// The draw of one code: DrawCodes' arithmetic, written out once for the scalar path.
inline std::uint8_t DrawOne(const CodeAliasEntry* table, std::uint32_t bits) {
  const std::uint32_t i = bits >> 24;
  const CodeAliasEntry entry = table[i];
  const bool keep = (bits & kCoinMask) < (entry >> 8);
  return static_cast<std::uint8_t>(keep ? i : entry & 0xFFu);
}

/// Up to eight codes from one step of the engines.
void DrawStepScalar(const std::uint8_t* in, int count, const CodeAliasEntry* tables,
                    FourLaneStream& lanes, std::uint8_t* out) {
  std::uint64_t words[FourLaneStream::kLanes];
  lanes.Step(words);
  for (int j = 0; j < count; ++j) {
    const auto bits = static_cast<std::uint32_t>(words[j / 2] >> (32 * (j % 2)));
    out[j] = DrawOne(tables + kCodeTableSize * in[j], bits);
  }
}

void DrawCodesScalar(const std::uint8_t* in, int n, const CodeAliasEntry* tables,
                     FourLaneStream& lanes, std::uint8_t* out) {
  for (int i = 0; i < n; i += kCodesPerStep) {
    DrawStepScalar(in + i, std::min(kCodesPerStep, n - i), tables, lanes, out + i);
  }
}

#if defined(__x86_64__)
/// DrawCodesScalar with the eight codes of a step in one vector. The table reads are eight
/// scalar loads: AVX2's gather instruction is slower on the processors measured (Zen 2).
DVE_AVX2 void DrawCodesAvx2(const std::uint8_t* in, int n, const CodeAliasEntry* tables,
                            FourLaneStream& lanes, std::uint8_t* out) {
  avx2::LaneState state = avx2::Load(lanes);
  const __m256i coin_mask = _mm256_set1_epi32(kCoinMask), alias_mask = _mm256_set1_epi32(0xFF);
  int i = 0;
  for (; i + kCodesPerStep <= n; i += kCodesPerStep) {
    const __m256i bits = avx2::Step(state);  // 32 bits a code
    const __m256i input =
        _mm256_cvtepu8_epi32(_mm_loadl_epi64(reinterpret_cast<const __m128i*>(in + i)));
    const __m256i index = _mm256_srli_epi32(bits, 24);
    alignas(32) std::uint32_t at[kCodesPerStep];
    _mm256_store_si256(reinterpret_cast<__m256i*>(at),
                       _mm256_or_si256(_mm256_slli_epi32(input, 8), index));
    const __m256i entry = _mm256_setr_epi32(
        static_cast<int>(tables[at[0]]), static_cast<int>(tables[at[1]]),
        static_cast<int>(tables[at[2]]), static_cast<int>(tables[at[3]]),
        static_cast<int>(tables[at[4]]), static_cast<int>(tables[at[5]]),
        static_cast<int>(tables[at[6]]), static_cast<int>(tables[at[7]]));
    // Both sides are below 2^20, so the signed comparison is the unsigned one.
    const __m256i keep =
        _mm256_cmpgt_epi32(_mm256_srli_epi32(entry, 8), _mm256_and_si256(bits, coin_mask));
    const __m256i code = _mm256_blendv_epi8(_mm256_and_si256(entry, alias_mask), index, keep);
    // 32-bit lanes to bytes (each 128-bit half packs on its own), then the halves together.
    const __m256i words = _mm256_packus_epi32(code, code);
    const __m256i bytes = _mm256_packus_epi16(words, words);
    _mm_storel_epi64(reinterpret_cast<__m128i*>(out + i),
                     _mm_unpacklo_epi32(_mm256_castsi256_si128(bytes),
                                        _mm256_extracti128_si256(bytes, 1)));
  }
  avx2::Store(state, lanes);
  if (i < n) DrawStepScalar(in + i, n - i, tables, lanes, out + i);
}

#endif

}  // namespace

std::vector<AliasSplit> BuildAliasTable(const std::vector<double>& pmf) {
  const int n = static_cast<int>(pmf.size());
  if (n == 0) throw std::invalid_argument("BuildAliasTable: the pmf is empty");
  double total = 0.0;
  for (const double p : pmf) total += p;
  // Vose's method: scaled probabilities n p_i, split into those below 1 and the rest.
  std::vector<double> scaled(n);
  std::vector<int> small, large;
  for (int i = 0; i < n; ++i) {
    scaled[i] = total > 0.0 ? pmf[i] / total * n : 1.0;
    (scaled[i] < 1.0 ? small : large).push_back(i);
  }
  // Entries left on either list at the end hold probability 1 up to rounding: they keep
  // themselves (alias = self, so the coin does not matter).
  std::vector<AliasSplit> table(n);
  for (int i = 0; i < n; ++i) table[i] = {kKeepAll, static_cast<std::uint32_t>(i)};
  while (!small.empty() && !large.empty()) {
    const int s = small.back();
    small.pop_back();
    const int l = large.back();
    const auto keep = static_cast<std::uint32_t>(
        std::min(std::floor(scaled[s] * 0x1.0p20 + 0.5), double(kKeepAll)));
    table[s] = {keep, static_cast<std::uint32_t>(l)};
    scaled[l] -= 1.0 - scaled[s];
    if (scaled[l] < 1.0) {
      large.pop_back();
      small.push_back(l);
    }
  }
  return table;
}

void AppendCodeAliasTable(const std::vector<double>& pmf, std::vector<CodeAliasEntry>& tables) {
  if (pmf.size() != kCodeTableSize) {
    throw std::invalid_argument("AppendCodeAliasTable: needs a pmf over 256 codes, got " +
                                std::to_string(pmf.size()));
  }
  for (const AliasSplit& entry : BuildAliasTable(pmf)) {
    tables.push_back(entry.keep << 8 | entry.alias);
  }
}

void DrawCodes(const std::uint8_t* in, int n, const CodeAliasEntry* tables,
               FourLaneStream& lanes, std::uint8_t* out, CodeDrawPath path) {
#if defined(__x86_64__)
  if (path == CodeDrawPath::kFastest && Avx2Available()) {
    DrawCodesAvx2(in, n, tables, lanes, out);
    return;
  }
#endif
  DrawCodesScalar(in, n, tables, lanes, out);
}

}  // namespace dve
