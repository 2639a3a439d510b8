#include "sim/sensors/smallest_to_the_right.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <limits>
#include <vector>

#include "sim/random/random_stream.h"

namespace dve {
namespace {

constexpr float kInfinity = std::numeric_limits<float>::infinity();

std::vector<float> BruteForce(const std::vector<float>& x) {
  std::vector<float> smallest(x.size(), kInfinity);
  for (std::size_t c = 0; c < x.size(); ++c) {
    for (std::size_t d = c + 1; d < x.size(); ++d) smallest[c] = std::min(smallest[c], x[d]);
  }
  return smallest;
}

/// A row as the occlusion test sees one: positions that rise along a surface, drops where a
/// nearer surface begins, flat runs, and pixels without return (+infinity).
std::vector<float> OcclusionLikeRow(int n, RandomStream& random) {
  std::vector<float> x(n);
  float position = -1.0f;
  for (float& value : x) {
    const double u = random.Uniform01();
    if (u < 0.03) {
      value = kInfinity;
      continue;
    }
    if (u < 0.08) position -= static_cast<float>(0.2 * random.Uniform01());  // a nearer surface
    if (u > 0.15) position += static_cast<float>(0.01 * random.Uniform01());  // else flat
    value = position;
  }
  return x;
}

TEST(SmallestToTheRightTest, BothPathsGiveTheSmallestValueToTheRightOfEveryPixel) {
  RandomStream random(5, "smallest_to_the_right_test");
  for (const int n : {0, 1, 2, 3, 7, 8, 9, 10, 11, 17, 640, 643}) {
    for (int trial = 0; trial < 20; ++trial) {
      std::vector<float> x = OcclusionLikeRow(n, random);
      if (trial == 0) {  // rising throughout: every block takes the vector min
        for (int c = 0; c < n; ++c) x[c] = 0.001f * static_cast<float>(c);
      }
      if (trial == 1) {  // independent values: almost every block takes scalar steps
        for (float& value : x) value = static_cast<float>(random.Uniform01());
      }
      const std::vector<float> expected = BruteForce(x);
      for (const ScanPath path : {ScanPath::kFastest, ScanPath::kScalar}) {
        std::vector<float> smallest(n, -1.0f);
        SmallestToTheRight(x.data(), n, smallest.data(), path);
        EXPECT_EQ(smallest, expected) << n << " pixels, trial " << trial << ", path "
                                      << static_cast<int>(path);
      }
    }
  }
}

}  // namespace
}  // namespace dve
