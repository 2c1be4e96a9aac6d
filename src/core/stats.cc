#include "src/core/stats.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace bench {

Stats computeStats(const std::vector<double>& v) {
  if (v.empty()) throw std::invalid_argument("statistics of an empty error series");
  Stats s;
  s.n = v.size();
  const double n = static_cast<double>(v.size());
  double sum = 0, sse = 0;
  s.min = v.front();
  s.max = v.front();
  for (double x : v) {
    sum += x;
    sse += x * x;
    s.min = std::min(s.min, x);
    s.max = std::max(s.max, x);
  }
  s.mean = sum / n;
  s.sse = sse;
  s.rmse = std::sqrt(sse / n);
  double var = 0;
  for (double x : v) var += (x - s.mean) * (x - s.mean);
  s.std = std::sqrt(var / n);
  s.median = percentile(v, 50.0);
  return s;
}

double percentile(std::vector<double> v, double p) {
  if (v.empty()) throw std::invalid_argument("percentile of an empty series");
  const double pos = p / 100.0 * static_cast<double>(v.size() - 1);
  const std::size_t lo = static_cast<std::size_t>(std::floor(pos));
  const std::size_t hi = std::min(lo + 1, v.size() - 1);
  std::nth_element(v.begin(), v.begin() + static_cast<long>(lo), v.end());
  const double a = v[lo];
  if (hi == lo) return a;
  const double b = *std::min_element(v.begin() + static_cast<long>(lo) + 1, v.end());
  return a + (b - a) * (pos - static_cast<double>(lo));
}

}  // namespace bench
