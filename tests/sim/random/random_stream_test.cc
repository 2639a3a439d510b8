#include "sim/random/random_stream.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace dve {
namespace {

std::vector<double> Draw(RandomStream& stream, int n) {
  std::vector<double> values;
  for (int i = 0; i < n; ++i) values.push_back(stream.Normal());
  return values;
}

TEST(RandomStreamTest, SameSeedAndNameGiveTheSameSequence) {
  RandomStream a(42, "imu"), b(42, "imu");
  EXPECT_EQ(Draw(a, 100), Draw(b, 100));
}

TEST(RandomStreamTest, StreamsDoNotDependOnCreationOrder) {
  RandomStream imu_first(7, "imu");
  RandomStream depth_second(7, "depth");
  const std::vector<double> imu_a = Draw(imu_first, 50);
  const std::vector<double> depth_a = Draw(depth_second, 50);

  RandomStream depth_first(7, "depth");
  RandomStream camera(7, "camera");  // an extra stream must not shift the others
  RandomStream imu_second(7, "imu");
  const std::vector<double> depth_b = Draw(depth_first, 50);
  Draw(camera, 10);
  const std::vector<double> imu_b = Draw(imu_second, 50);
  EXPECT_EQ(imu_a, imu_b);
  EXPECT_EQ(depth_a, depth_b);
}

TEST(RandomStreamTest, DifferentNamesOrSeedsGiveDifferentSequences) {
  RandomStream imu(7, "imu"), depth(7, "depth"), imu_other_seed(8, "imu");
  const std::vector<double> base = Draw(imu, 20);
  EXPECT_NE(base, Draw(depth, 20));
  EXPECT_NE(base, Draw(imu_other_seed, 20));
  EXPECT_NE(DeriveStreamSeed(7, "imu"), DeriveStreamSeed(7, "imu2"));
}

// Pinned when the generator was written: the project's noise must not change silently with a
// compiler, standard library or refactoring. Changing these values changes every run's noise.
TEST(RandomStreamTest, OutputIsPinned) {
  RandomStream stream(1, "pinned");
  EXPECT_EQ(stream.seed(), 0xdbe4dd9f20ea3118ULL);
  EXPECT_EQ(stream.NextU64(), 0x92a29f6898149792ULL);
}

TEST(RandomStreamTest, UniformStaysInItsInterval) {
  RandomStream stream(3, "uniform");
  for (int i = 0; i < 100000; ++i) {
    const double u = stream.Uniform01();
    ASSERT_GE(u, 0.0);
    ASSERT_LT(u, 1.0);
    const double v = stream.Uniform(-2.0, 5.0);
    ASSERT_GE(v, -2.0);
    ASSERT_LT(v, 5.0);
  }
}

struct Moments {
  double mean;
  double variance;
};

template <class Sampler>
Moments SampleMoments(int n, Sampler sample) {
  double sum = 0.0, sum_sq = 0.0;
  for (int i = 0; i < n; ++i) {
    const double x = sample();
    sum += x;
    sum_sq += x * x;
  }
  const double mean = sum / n;
  return {mean, (sum_sq - n * mean * mean) / (n - 1)};
}

TEST(RandomStreamTest, NormalHasZeroMeanAndUnitVariance) {
  RandomStream stream(11, "normal");
  constexpr int kSamples = 1'000'000;
  const Moments m = SampleMoments(kSamples, [&] { return stream.Normal(); });
  // Standard errors: mean 1/sqrt(n) = 1e-3, variance sqrt(2/n) = 1.4e-3; bounds are 5 sigma.
  EXPECT_NEAR(m.mean, 0.0, 5e-3);
  EXPECT_NEAR(m.variance, 1.0, 7e-3);
}

TEST(RandomStreamTest, PoissonMeanAndVarianceEqualTheRate) {
  RandomStream stream(5, "poisson");
  constexpr int kSamples = 200'000;
  for (const double rate : {0.5, 3.0, 9.9, 10.0, 50.0, 1000.0}) {
    const Moments m = SampleMoments(kSamples, [&] { return double(stream.Poisson(rate)); });
    // Standard error of the mean sqrt(rate / n); of the variance about
    // sqrt((2 rate^2 + rate) / n). Bounds are 5 standard errors.
    EXPECT_NEAR(m.mean, rate, 5.0 * std::sqrt(rate / kSamples)) << rate;
    EXPECT_NEAR(m.variance, rate, 5.0 * std::sqrt((2 * rate * rate + rate) / kSamples)) << rate;
  }
  EXPECT_EQ(stream.Poisson(0.0), 0);
  EXPECT_THROW(stream.Poisson(-1.0), std::invalid_argument);
}

}  // namespace
}  // namespace dve
