#include "sim/random/four_lane_stream.h"

#include <algorithm>
#include <cstring>
#include <string>

#include "sim/random/random_stream.h"

#if defined(__x86_64__)
#include "sim/random/four_lane_stream_avx2.h"
#endif

namespace dve {
namespace {

inline std::uint64_t RotateLeft(std::uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }

#if defined(__x86_64__)
DVE_AVX2 void FillFromLanesAvx2(FourLaneStream& lanes, std::uint64_t* out, std::size_t steps) {
  avx2::LaneState state = avx2::Load(lanes);
  for (std::size_t i = 0; i < steps; ++i) {
    _mm256_storeu_si256(reinterpret_cast<__m256i*>(out + FourLaneStream::kLanes * i),
                        avx2::Step(state));
  }
  avx2::Store(state, lanes);
}
#endif

}  // namespace

FourLaneStream::FourLaneStream(std::uint64_t seed) : state{} {
  for (int l = 0; l < kLanes; ++l) {
    const RandomStream lane(seed, "lane " + std::to_string(l));
    for (int w = 0; w < 4; ++w) state[kLanes * w + l] = lane.engine_state()[w];
  }
}

void FourLaneStream::Step(std::uint64_t (&words)[kLanes]) {
  for (int l = 0; l < kLanes; ++l) {
    std::uint64_t &s0 = state[l], &s1 = state[kLanes + l], &s2 = state[2 * kLanes + l],
                  &s3 = state[3 * kLanes + l];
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

void FillFromLanes(FourLaneStream& lanes, std::uint64_t* out, std::size_t count) {
  const std::size_t whole_steps = count / FourLaneStream::kLanes;
  std::size_t done = 0;
#if defined(__x86_64__)
  if (Avx2Available()) {
    FillFromLanesAvx2(lanes, out, whole_steps);
    done = whole_steps * FourLaneStream::kLanes;
  }
#endif
  for (; done < count; done += FourLaneStream::kLanes) {
    std::uint64_t words[FourLaneStream::kLanes];
    lanes.Step(words);
    std::memcpy(out + done, words,
                std::min<std::size_t>(FourLaneStream::kLanes, count - done) * sizeof words[0]);
  }
}

}  // namespace dve
