#pragma once

// FourLaneStream's step in AVX2 registers, for the loops that draw from it in vector code
// (include only in x86-64 translation units; the functions carry their own target).
#include <immintrin.h>

#include "estimator/core/vector_clones.h"
#include "sim/random/four_lane_stream.h"

namespace dve::avx2 {

/// The four lanes' state, one vector per word of xoshiro256**'s state.
struct LaneState {
  __m256i s0, s1, s2, s3;
};

DVE_AVX2 inline LaneState Load(const FourLaneStream& lanes) {
  const auto* state = reinterpret_cast<const __m256i*>(lanes.state.data());
  return {_mm256_loadu_si256(state), _mm256_loadu_si256(state + 1),
          _mm256_loadu_si256(state + 2), _mm256_loadu_si256(state + 3)};
}

DVE_AVX2 inline void Store(const LaneState& s, FourLaneStream& lanes) {
  auto* state = reinterpret_cast<__m256i*>(lanes.state.data());
  _mm256_storeu_si256(state, s.s0);
  _mm256_storeu_si256(state + 1, s.s1);
  _mm256_storeu_si256(state + 2, s.s2);
  _mm256_storeu_si256(state + 3, s.s3);
}

DVE_AVX2 inline __m256i RotateLeft(__m256i x, int k) {
  return _mm256_or_si256(_mm256_slli_epi64(x, k), _mm256_srli_epi64(x, 64 - k));
}

/// One step of the four lanes: lane l's output in 64-bit lane l (x 5 and x 9 as shifts and
/// adds).
DVE_AVX2 inline __m256i Step(LaneState& s) {
  const __m256i times5 = _mm256_add_epi64(_mm256_slli_epi64(s.s1, 2), s.s1);
  const __m256i rotated = RotateLeft(times5, 7);
  const __m256i out = _mm256_add_epi64(_mm256_slli_epi64(rotated, 3), rotated);
  const __m256i t = _mm256_slli_epi64(s.s1, 17);
  s.s2 = _mm256_xor_si256(s.s2, s.s0);
  s.s3 = _mm256_xor_si256(s.s3, s.s1);
  s.s1 = _mm256_xor_si256(s.s1, s.s2);
  s.s0 = _mm256_xor_si256(s.s0, s.s3);
  s.s2 = _mm256_xor_si256(s.s2, t);
  s.s3 = RotateLeft(s.s3, 45);
  return out;
}

}  // namespace dve::avx2
