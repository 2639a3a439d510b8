#include "sim/sensors/code_draws.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "sim/random/random_stream.h"

namespace dve {
namespace {

constexpr std::uint32_t kKeepAll = (1u << 20) - 1;

/// 256 tables of random entries (any keep fraction and alias: DrawCodes does not care whether
/// they describe a normalised distribution).
std::vector<CodeAliasEntry> RandomTables(RandomStream& random) {
  std::vector<CodeAliasEntry> tables(kCodeTableSize * kCodeTableSize);
  for (CodeAliasEntry& entry : tables) {
    entry = static_cast<std::uint32_t>(random.NextU64() % (kKeepAll + 1)) << 8 |
            static_cast<std::uint32_t>(random.NextU64() % 256);
  }
  return tables;
}

TEST(CodeDrawsTest, VectorAndScalarPathsGiveTheSameCodesAndLeaveTheSameLanes) {
  RandomStream random(7, "code_draws_test");
  const std::vector<CodeAliasEntry> tables = RandomTables(random);
  for (const int n : {0, 1, 7, 8, 9, 15, 1920, 1923}) {
    std::vector<std::uint8_t> in(n), fastest(n), scalar(n);
    for (auto& v : in) v = static_cast<std::uint8_t>(random.NextU64());
    FourLaneStream a(11), b(11);
    for (int row = 0; row < 3; ++row) {
      DrawCodes(in.data(), n, tables.data(), a, fastest.data());
      DrawCodes(in.data(), n, tables.data(), b, scalar.data(), CodeDrawPath::kScalar);
      EXPECT_EQ(fastest, scalar) << n << " values, row " << row;
      EXPECT_EQ(a.state, b.state) << n << " values, row " << row;
    }
  }
}

TEST(CodeDrawsTest, LaneLGivesCodesTwoLAndTwoLPlusOneFromItsWordsHalves) {
  // Entries that keep themselves: the code is the top byte of its 32 random bits.
  std::vector<CodeAliasEntry> tables(kCodeTableSize * kCodeTableSize);
  for (std::size_t i = 0; i < tables.size(); ++i) tables[i] = kKeepAll << 8 | (i % 256);
  constexpr int kSteps = 5;
  const std::vector<std::uint8_t> in(8 * kSteps, 200);
  for (const CodeDrawPath path : {CodeDrawPath::kFastest, CodeDrawPath::kScalar}) {
    FourLaneStream lanes(3);
    std::vector<std::uint8_t> out(in.size());
    DrawCodes(in.data(), static_cast<int>(in.size()), tables.data(), lanes, out.data(), path);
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

TEST(CodeDrawsTest, DrawsFollowEachInputsOwnTable) {
  // Input 3: codes 10 and 11 at 1/8 and 7/8; input 4: code 200 only.
  std::vector<double> pmf3(kCodeTableSize, 0.0), pmf4(kCodeTableSize, 0.0);
  pmf3[10] = 1.0, pmf3[11] = 7.0, pmf4[200] = 0.5;
  std::vector<double> flat(kCodeTableSize, 1.0);
  std::vector<CodeAliasEntry> tables;
  for (int input = 0; input < kCodeTableSize; ++input) {
    AppendCodeAliasTable(input == 3 ? pmf3 : input == 4 ? pmf4 : flat, tables);
  }
  ASSERT_EQ(tables.size(), kCodeTableSize * kCodeTableSize);
  const int n = 160000;
  std::vector<std::uint8_t> in(n), out(n);
  for (int i = 0; i < n; ++i) in[i] = i % 2 == 0 ? 3 : 4;
  FourLaneStream lanes(5);
  DrawCodes(in.data(), n, tables.data(), lanes, out.data());
  int tens = 0;
  for (int i = 0; i < n; i += 2) {
    ASSERT_TRUE(out[i] == 10 || out[i] == 11) << int(out[i]);
    ASSERT_EQ(out[i + 1], 200);
    tens += out[i] == 10;
  }
  // Binomial(80000, 1/8): mean 10000, standard deviation 94.
  EXPECT_NEAR(tens, 10000, 5 * 94);
}

TEST(CodeDrawsTest, AliasTableHoldsThePmfToItsResolution) {
  std::vector<double> pmf(37);
  for (std::size_t i = 0; i < pmf.size(); ++i) pmf[i] = i % 5 == 0 ? 0.0 : std::exp(-0.1 * i);
  double total = 0.0;
  for (const double p : pmf) total += p;
  const std::vector<AliasSplit> table = BuildAliasTable(pmf);
  ASSERT_EQ(table.size(), pmf.size());
  // P(i) = (keep_i + sum over entries j aliasing to i of (2^20 - keep_j)) / (n 2^20).
  std::vector<double> held(pmf.size(), 0.0);
  for (std::size_t j = 0; j < table.size(); ++j) {
    ASSERT_LT(table[j].keep, 1u << 20);
    ASSERT_LT(table[j].alias, pmf.size());
    held[j] += table[j].keep;
    held[table[j].alias] += (1u << 20) - table[j].keep;
  }
  for (std::size_t i = 0; i < pmf.size(); ++i) {
    const double p = held[i] / (pmf.size() * 0x1.0p20);
    if (pmf[i] == 0.0) {
      EXPECT_EQ(p, 0.0) << i;
    } else {
      EXPECT_NEAR(p, pmf[i] / total, 2.0 / (pmf.size() * 0x1.0p20) * pmf.size()) << i;
    }
  }
  EXPECT_THROW(BuildAliasTable({}), std::invalid_argument);
  std::vector<CodeAliasEntry> tables;
  EXPECT_THROW(AppendCodeAliasTable(pmf, tables), std::invalid_argument);  // not 256 codes
}

}  // namespace
}  // namespace dve
