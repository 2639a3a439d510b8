#include "sim/sensors/code_draws.h"

#include <gtest/gtest.h>

#include <stdexcept>
#include <vector>

#include "sim/random/random_stream.h"

namespace dve {
namespace {

constexpr std::uint32_t kKeepAll = (1u << 20) - 1;

/// 256 random alias tables (any keep fraction and alias: DrawCodes does not care whether they
/// describe a normalised distribution).
struct RandomTables {
  std::vector<PackedCodeTable> tables;
  std::vector<std::uint32_t> entries;
};
RandomTables MakeRandomTables(RandomStream& random) {
  RandomTables t;
  for (int input = 0; input < 256; ++input) {
    const auto support = static_cast<std::uint32_t>(1 + random.NextU64() % 256);
    const auto first = static_cast<std::uint32_t>(random.NextU64() % (257 - support));
    t.tables.push_back(
        PackCodeTable(static_cast<std::uint32_t>(t.entries.size()), support, first));
    for (std::uint32_t i = 0; i < support; ++i) {
      const auto keep = static_cast<std::uint32_t>(random.NextU64() % (kKeepAll + 1));
      t.entries.push_back(keep << 12 | static_cast<std::uint32_t>(random.NextU64() % support));
    }
  }
  return t;
}

TEST(CodeDrawsTest, VectorAndScalarPathsGiveTheSameCodesAndLeaveTheSameLanes) {
  RandomStream random(7, "code_draws_test");
  const RandomTables t = MakeRandomTables(random);
  for (const int n : {0, 1, 7, 8, 9, 15, 1920, 1923}) {
    std::vector<std::uint8_t> in(n), fastest(n), scalar(n);
    for (auto& v : in) v = static_cast<std::uint8_t>(random.NextU64());
    FourLaneStream a(11), b(11);
    for (int row = 0; row < 3; ++row) {
      DrawCodes(in.data(), n, t.tables.data(), t.entries.data(), a, fastest.data());
      DrawCodes(in.data(), n, t.tables.data(), t.entries.data(), b, scalar.data(),
                CodeDrawPath::kScalar);
      EXPECT_EQ(fastest, scalar) << n << " values, row " << row;
      EXPECT_EQ(a.state, b.state) << n << " values, row " << row;
    }
  }
}

TEST(CodeDrawsTest, LaneLGivesCodesTwoLAndTwoLPlusOneFromItsWordsHalves) {
  // One table over all 256 codes whose entries keep themselves: the code is the top byte of
  // its 32 random bits.
  const std::vector<PackedCodeTable> tables(256, PackCodeTable(0, 256, 0));
  std::vector<std::uint32_t> entries(256);
  for (std::uint32_t i = 0; i < 256; ++i) entries[i] = kKeepAll << 12 | i;
  constexpr int kSteps = 5;
  const std::vector<std::uint8_t> in(8 * kSteps, 0);
  for (const CodeDrawPath path : {CodeDrawPath::kFastest, CodeDrawPath::kScalar}) {
    FourLaneStream lanes(3);
    std::vector<std::uint8_t> out(in.size());
    DrawCodes(in.data(), static_cast<int>(in.size()), tables.data(), entries.data(), lanes,
              out.data(), path);
    for (int l = 0; l < 4; ++l) {
      RandomStream lane(3, "lane " + std::to_string(l));
      for (int step = 0; step < kSteps; ++step) {
        const std::uint64_t word = lane.NextU64();
        EXPECT_EQ(out[8 * step + 2 * l], word >> 24 & 0xFF) << "lane " << l << " step " << step;
        EXPECT_EQ(out[8 * step + 2 * l + 1], word >> 56) << "lane " << l << " step " << step;
      }
    }
  }
}

TEST(CodeDrawsTest, CoinChoosesBetweenTheEntryAndItsAlias) {
  // Two codes (10 and 11); entry 0 keeps 10 with probability 1/4, else gives its alias 11;
  // entry 1 always keeps 11. So P(10) = 1/8.
  const std::vector<PackedCodeTable> tables(256, PackCodeTable(0, 2, 10));
  const std::vector<std::uint32_t> entries{(1u << 18) << 12 | 1, kKeepAll << 12 | 1};
  const int n = 80000;
  const std::vector<std::uint8_t> in(n, 42);
  std::vector<std::uint8_t> out(n);
  FourLaneStream lanes(5);
  DrawCodes(in.data(), n, tables.data(), entries.data(), lanes, out.data());
  int tens = 0;
  for (const std::uint8_t code : out) {
    ASSERT_TRUE(code == 10 || code == 11) << int(code);
    tens += code == 10;
  }
  // Binomial(80000, 1/8): mean 10000, standard deviation 94.
  EXPECT_NEAR(tens, 10000, 5 * 94);
}

TEST(CodeDrawsTest, PackingRefusesTablesThatDoNotFit) {
  EXPECT_NO_THROW(PackCodeTable(0xFFFF, 1, 255));
  EXPECT_NO_THROW(PackCodeTable(0, 256, 0));
  EXPECT_THROW(PackCodeTable(0x10000, 1, 0), std::invalid_argument);
  EXPECT_THROW(PackCodeTable(0, 0, 0), std::invalid_argument);
  EXPECT_THROW(PackCodeTable(0, 257, 0), std::invalid_argument);
  EXPECT_THROW(PackCodeTable(0, 2, 255), std::invalid_argument);
}

}  // namespace
}  // namespace dve
