#include "sim/random/four_lane_stream.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "sim/random/random_stream.h"

namespace dve {
namespace {

TEST(FourLaneStreamTest, EachLaneIsTheNamedRandomStream) {
  FourLaneStream lanes(42);
  std::vector<RandomStream> streams;
  for (int l = 0; l < 4; ++l) streams.emplace_back(42, "lane " + std::to_string(l));
  for (int step = 0; step < 100; ++step) {
    std::uint64_t words[FourLaneStream::kLanes];
    lanes.Step(words);
    for (int l = 0; l < 4; ++l) ASSERT_EQ(words[l], streams[l].NextU64()) << l << " " << step;
  }
}

TEST(FourLaneStreamTest, FillGivesTheStepsOutputsInOrderAndDropsAPartialStepsRest) {
  for (const std::size_t count : {0, 1, 3, 4, 5, 17, 1027}) {
    FourLaneStream filled(9), stepped(9);
    std::vector<std::uint64_t> out(count);
    FillFromLanes(filled, out.data(), count);
    std::vector<std::uint64_t> expected;
    while (expected.size() < count) {
      std::uint64_t words[FourLaneStream::kLanes];
      stepped.Step(words);
      expected.insert(expected.end(), words, words + FourLaneStream::kLanes);
    }
    expected.resize(count);
    EXPECT_EQ(out, expected) << count;
    EXPECT_EQ(filled.state, stepped.state) << count;
  }
}

}  // namespace
}  // namespace dve
