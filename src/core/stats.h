#pragma once
// Summary statistics of an error series (population std, numpy-style median).
#include <cstddef>
#include <vector>

namespace bench {

struct Stats {
  std::size_t n = 0;
  double rmse = 0, mean = 0, median = 0, std = 0, min = 0, max = 0, sse = 0;
};

// Throws std::invalid_argument on an empty series.
Stats computeStats(const std::vector<double>& values);
// Linear-interpolated percentile (numpy default), p in [0, 100].
double percentile(std::vector<double> values, double p);

}  // namespace bench
