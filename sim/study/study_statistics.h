#pragma once

#include <vector>

namespace dve {

/// A binomial proportion's 95 % interval by Wilson's score method: good at rates near 0 or 1
/// and for small n, where the normal approximation gives bounds outside [0, 1].
struct WilsonInterval {
  double low = 0.0;
  double high = 1.0;
};
/// `successes` of `n` trials; n = 0 gives [0, 1].
WilsonInterval Wilson95(int successes, int n);

/// Median, mean and 90th percentile of a sample (linear interpolation between order
/// statistics, as numpy's default); all NaN for an empty sample.
struct SampleSummary {
  double median = 0.0;
  double mean = 0.0;
  double p90 = 0.0;
  int n = 0;
};
SampleSummary Summarise(std::vector<double> values);

}  // namespace dve
