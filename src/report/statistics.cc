#include "src/report/statistics.h"

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>

namespace bench {

Interval bootstrapMeanCI(const std::vector<double>& v, std::uint64_t seed, int resamples, double confidence) {
  if (v.empty()) throw std::invalid_argument("bootstrap of an empty sample");
  if (v.size() == 1) return {v[0], v[0]};
  std::mt19937_64 rng(seed);
  std::uniform_int_distribution<std::size_t> pick(0, v.size() - 1);
  std::vector<double> means(static_cast<std::size_t>(resamples));
  for (double& m : means) {
    double s = 0;
    for (std::size_t i = 0; i < v.size(); ++i) s += v[pick(rng)];
    m = s / static_cast<double>(v.size());
  }
  std::sort(means.begin(), means.end());
  const double a = (1 - confidence) / 2;
  auto q = [&](double p) {
    const double pos = p * static_cast<double>(means.size() - 1);
    const std::size_t lo = static_cast<std::size_t>(pos), hi = std::min(lo + 1, means.size() - 1);
    return means[lo] + (means[hi] - means[lo]) * (pos - static_cast<double>(lo));
  };
  return {q(a), q(1 - a)};
}

WilcoxonResult wilcoxonSignedRank(const std::vector<double>& x, const std::vector<double>& y) {
  if (x.size() != y.size()) throw std::invalid_argument("wilcoxon: samples differ in size");
  std::vector<double> d;
  for (std::size_t i = 0; i < x.size(); ++i)
    if (x[i] - y[i] != 0) d.push_back(x[i] - y[i]);
  WilcoxonResult r;
  r.n = d.size();
  if (d.empty()) return r;
  // Ranks of |d|, ties get the average rank.
  std::vector<std::size_t> idx(d.size());
  for (std::size_t i = 0; i < idx.size(); ++i) idx[i] = i;
  std::sort(idx.begin(), idx.end(), [&](std::size_t a, std::size_t b) { return std::abs(d[a]) < std::abs(d[b]); });
  std::vector<double> rank(d.size());
  double tie_term = 0;
  bool ties = false;
  for (std::size_t i = 0; i < idx.size();) {
    std::size_t j = i;
    while (j + 1 < idx.size() && std::abs(d[idx[j + 1]]) == std::abs(d[idx[i]])) ++j;
    const double avg = (static_cast<double>(i) + static_cast<double>(j)) / 2.0 + 1.0;
    for (std::size_t k = i; k <= j; ++k) rank[idx[k]] = avg;
    const double t = static_cast<double>(j - i + 1);
    if (t > 1) ties = true;
    tie_term += t * t * t - t;
    i = j + 1;
  }
  for (std::size_t i = 0; i < d.size(); ++i) (d[i] > 0 ? r.w_plus : r.w_minus) += rank[i];
  const double n = static_cast<double>(r.n);
  r.effect = (r.w_plus - r.w_minus) / (r.w_plus + r.w_minus);
  const double w = std::min(r.w_plus, r.w_minus);
  if (r.n <= 25 && !ties) {
    // Exact null distribution of W+ by counting subsets of {1..n} with each rank sum.
    const int max_sum = static_cast<int>(n * (n + 1) / 2);
    std::vector<double> count(static_cast<std::size_t>(max_sum) + 1, 0.0);
    count[0] = 1;
    for (int k = 1; k <= static_cast<int>(r.n); ++k)
      for (int s = max_sum; s >= k; --s) count[static_cast<std::size_t>(s)] += count[static_cast<std::size_t>(s - k)];
    double tail = 0;
    for (int s = 0; s <= static_cast<int>(w); ++s) tail += count[static_cast<std::size_t>(s)];
    r.p_value = std::min(1.0, 2.0 * tail / std::pow(2.0, n));
    r.exact = true;
    return r;
  }
  const double mean = n * (n + 1) / 4.0;
  const double var = n * (n + 1) * (2 * n + 1) / 24.0 - tie_term / 48.0;
  r.z = (w - mean + 0.5) / std::sqrt(var);  // continuity correction towards the mean
  r.p_value = std::min(1.0, std::erfc(std::abs(r.z) / std::sqrt(2.0)));
  return r;
}

}  // namespace bench
