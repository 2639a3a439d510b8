#include "sim/sensors/code_draws.h"

#include <algorithm>
#include <stdexcept>
#include <string>

#include "sim/random/random_stream.h"

#if defined(__x86_64__)
#include <immintrin.h>
#endif

namespace dve {
namespace {

constexpr int kLanes = 4;
constexpr int kCodesPerStep = 2 * kLanes;

inline std::uint64_t RotateLeft(std::uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }

/// One step of the four engines (RandomStream::NextU64 in each lane).
void Step(std::array<std::uint64_t, 16>& s, std::uint64_t (&words)[kLanes]) {
  for (int l = 0; l < kLanes; ++l) {
    std::uint64_t &s0 = s[l], &s1 = s[kLanes + l], &s2 = s[2 * kLanes + l],
                  &s3 = s[3 * kLanes + l];
    words[l] = RotateLeft(s1 * 5, 7) * 9;
    const std::uint64_t t = s1 << 17;
    s2 ^= s0;
    s3 ^= s1;
    s1 ^= s2;
    s0 ^= s3;
    s2 ^= t;
    s3 = RotateLeft(s3, 45);
  }
}

/// The draw of one code: DrawCodes' arithmetic, written out once for the scalar path.
inline std::uint8_t DrawOne(PackedCodeTable table, std::uint32_t bits,
                            const std::uint32_t* entries) {
  const std::uint32_t support = ((table >> 16) & 0xFFu) + 1;
  const std::uint64_t scaled = static_cast<std::uint64_t>(bits) * support;
  const auto i = static_cast<std::uint32_t>(scaled >> 32);
  const std::uint32_t entry = entries[(table & 0xFFFFu) + i];
  const bool keep = (static_cast<std::uint32_t>(scaled) >> 12) < (entry >> 12);
  return static_cast<std::uint8_t>((table >> 24) + (keep ? i : entry & 0xFFFu));
}

/// Up to eight codes from one step of the engines.
void DrawStepScalar(const std::uint8_t* in, int count, const PackedCodeTable* tables,
                    const std::uint32_t* entries, FourLaneStream& lanes, std::uint8_t* out) {
  std::uint64_t words[kLanes];
  Step(lanes.state, words);
  for (int j = 0; j < count; ++j) {
    const auto bits = static_cast<std::uint32_t>(words[j / 2] >> (32 * (j % 2)));
    out[j] = DrawOne(tables[in[j]], bits, entries);
  }
}

void DrawCodesScalar(const std::uint8_t* in, int n, const PackedCodeTable* tables,
                     const std::uint32_t* entries, FourLaneStream& lanes, std::uint8_t* out) {
  for (int i = 0; i < n; i += kCodesPerStep) {
    DrawStepScalar(in + i, std::min(kCodesPerStep, n - i), tables, entries, lanes, out + i);
  }
}

#if defined(__x86_64__)
#define DVE_AVX2 __attribute__((target("avx2")))

DVE_AVX2 inline __m256i RotateLeft(__m256i x, int k) {
  return _mm256_or_si256(_mm256_slli_epi64(x, k), _mm256_srli_epi64(x, 64 - k));
}

/// DrawCodesScalar with the eight codes of a step in one vector. The two table reads are
/// eight scalar loads each: AVX2's gather instruction is slower on the processors measured
/// (Zen 2: 1.94 against 1.32 ms a 640 x 480 frame).
DVE_AVX2 void DrawCodesAvx2(const std::uint8_t* in, int n, const PackedCodeTable* tables,
                            const std::uint32_t* entries, FourLaneStream& lanes,
                            std::uint8_t* out) {
  auto* state = reinterpret_cast<__m256i*>(lanes.state.data());
  __m256i s0 = _mm256_loadu_si256(state), s1 = _mm256_loadu_si256(state + 1),
          s2 = _mm256_loadu_si256(state + 2), s3 = _mm256_loadu_si256(state + 3);
  const __m256i low_byte = _mm256_set1_epi32(0xFF), one = _mm256_set1_epi32(1);
  const __m256i low_half = _mm256_set1_epi32(0xFFFF), alias_mask = _mm256_set1_epi32(0xFFF);
  int i = 0;
  for (; i + kCodesPerStep <= n; i += kCodesPerStep) {
    // xoshiro256** in each 64-bit lane: x 5 and x 9 as shifts and adds.
    const __m256i times5 = _mm256_add_epi64(_mm256_slli_epi64(s1, 2), s1);
    const __m256i rotated = RotateLeft(times5, 7);
    const __m256i bits = _mm256_add_epi64(_mm256_slli_epi64(rotated, 3), rotated);
    const __m256i t = _mm256_slli_epi64(s1, 17);
    s2 = _mm256_xor_si256(s2, s0);
    s3 = _mm256_xor_si256(s3, s1);
    s1 = _mm256_xor_si256(s1, s2);
    s0 = _mm256_xor_si256(s0, s3);
    s2 = _mm256_xor_si256(s2, t);
    s3 = RotateLeft(s3, 45);

    const std::uint8_t* v = in + i;
    const __m256i table = _mm256_setr_epi32(
        static_cast<int>(tables[v[0]]), static_cast<int>(tables[v[1]]),
        static_cast<int>(tables[v[2]]), static_cast<int>(tables[v[3]]),
        static_cast<int>(tables[v[4]]), static_cast<int>(tables[v[5]]),
        static_cast<int>(tables[v[6]]), static_cast<int>(tables[v[7]]));
    const __m256i support =
        _mm256_add_epi32(_mm256_and_si256(_mm256_srli_epi32(table, 16), low_byte), one);
    // bits x support in 64 bits, the even and the odd 32-bit lanes apart.
    const __m256i even = _mm256_mul_epu32(bits, support);
    const __m256i odd = _mm256_mul_epu32(_mm256_srli_epi64(bits, 32), _mm256_srli_epi64(support, 32));
    const __m256i index = _mm256_blend_epi32(_mm256_srli_epi64(even, 32), odd, 0xAA);
    const __m256i coin = _mm256_blend_epi32(even, _mm256_slli_epi64(odd, 32), 0xAA);
    alignas(32) std::uint32_t at[kCodesPerStep];
    _mm256_store_si256(reinterpret_cast<__m256i*>(at),
                       _mm256_add_epi32(_mm256_and_si256(table, low_half), index));
    const __m256i entry = _mm256_setr_epi32(
        static_cast<int>(entries[at[0]]), static_cast<int>(entries[at[1]]),
        static_cast<int>(entries[at[2]]), static_cast<int>(entries[at[3]]),
        static_cast<int>(entries[at[4]]), static_cast<int>(entries[at[5]]),
        static_cast<int>(entries[at[6]]), static_cast<int>(entries[at[7]]));
    // Both sides are below 2^20, so the signed comparison is the unsigned one.
    const __m256i keep =
        _mm256_cmpgt_epi32(_mm256_srli_epi32(entry, 12), _mm256_srli_epi32(coin, 12));
    const __m256i code = _mm256_add_epi32(
        _mm256_srli_epi32(table, 24),
        _mm256_blendv_epi8(_mm256_and_si256(entry, alias_mask), index, keep));
    // 32-bit lanes to bytes (each 128-bit half packs on its own), then the halves together.
    const __m256i words = _mm256_packus_epi32(code, code);
    const __m256i bytes = _mm256_packus_epi16(words, words);
    _mm_storel_epi64(reinterpret_cast<__m128i*>(out + i),
                     _mm_unpacklo_epi32(_mm256_castsi256_si128(bytes),
                                        _mm256_extracti128_si256(bytes, 1)));
  }
  _mm256_storeu_si256(state, s0);
  _mm256_storeu_si256(state + 1, s1);
  _mm256_storeu_si256(state + 2, s2);
  _mm256_storeu_si256(state + 3, s3);
  if (i < n) DrawStepScalar(in + i, n - i, tables, entries, lanes, out + i);
}

bool HaveAvx2() {
  static const bool have = __builtin_cpu_supports("avx2");
  return have;
}
#endif

}  // namespace

PackedCodeTable PackCodeTable(std::uint32_t entry_offset, std::uint32_t support,
                              std::uint32_t first_code) {
  if (entry_offset > 0xFFFFu || support < 1 || support > 256 || first_code + support > 256) {
    throw std::invalid_argument("PackCodeTable: a table of " + std::to_string(support) +
                                " codes from " + std::to_string(first_code) + " at entry " +
                                std::to_string(entry_offset) + " does not fit its 32 bits");
  }
  return entry_offset | (support - 1) << 16 | first_code << 24;
}

FourLaneStream::FourLaneStream(std::uint64_t seed) : state{} {
  for (int l = 0; l < kLanes; ++l) {
    const RandomStream lane(seed, "lane " + std::to_string(l));
    for (int w = 0; w < 4; ++w) state[kLanes * w + l] = lane.engine_state()[w];
  }
}

void DrawCodes(const std::uint8_t* in, int n, const PackedCodeTable* tables,
               const std::uint32_t* entries, FourLaneStream& lanes, std::uint8_t* out,
               CodeDrawPath path) {
#if defined(__x86_64__)
  if (path == CodeDrawPath::kFastest && HaveAvx2()) {
    DrawCodesAvx2(in, n, tables, entries, lanes, out);
    return;
  }
#endif
  DrawCodesScalar(in, n, tables, entries, lanes, out);
}

}  // namespace dve
