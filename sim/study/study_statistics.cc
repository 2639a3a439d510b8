#include "sim/study/study_statistics.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

namespace dve {
namespace {

// Linear interpolation between order statistics of a sorted sample (numpy's "linear").
double Quantile(const std::vector<double>& sorted, double q) {
  const double position = q * static_cast<double>(sorted.size() - 1);
  const std::size_t below = static_cast<std::size_t>(std::floor(position));
  const std::size_t above = std::min(below + 1, sorted.size() - 1);
  const double fraction = position - static_cast<double>(below);
  return sorted[below] + fraction * (sorted[above] - sorted[below]);
}

}  // namespace

WilsonInterval Wilson95(int successes, int n) {
  if (n <= 0) return {0.0, 1.0};
  constexpr double z = 1.959963984540054;  // the normal's 97.5 % quantile
  const double p = static_cast<double>(successes) / n;
  const double z2n = z * z / n;
  const double centre = (p + z2n / 2.0) / (1.0 + z2n);
  const double half = z * std::sqrt(p * (1.0 - p) / n + z2n / (4.0 * n)) / (1.0 + z2n);
  return {std::max(0.0, centre - half), std::min(1.0, centre + half)};
}

SampleSummary Summarise(std::vector<double> values) {
  SampleSummary s;
  s.n = static_cast<int>(values.size());
  if (values.empty()) {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    s.median = s.mean = s.p90 = nan;
    return s;
  }
  std::sort(values.begin(), values.end());
  s.median = Quantile(values, 0.5);
  s.p90 = Quantile(values, 0.9);
  s.mean = std::accumulate(values.begin(), values.end(), 0.0) / static_cast<double>(values.size());
  return s;
}

}  // namespace dve
