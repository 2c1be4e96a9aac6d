#pragma once
// Statistics over repeats and across datasets: bootstrap confidence intervals of a mean and the
// Wilcoxon signed-rank test for paired comparisons. Numerics only.
#include <cstdint>
#include <vector>

namespace bench {

struct Interval {
  double lo = 0, hi = 0;
};

// Percentile bootstrap of the mean (B resamples), reproducible from `seed`.
Interval bootstrapMeanCI(const std::vector<double>& values, std::uint64_t seed, int resamples = 10000, double confidence = 0.95);

struct WilcoxonResult {
  std::size_t n = 0;               // pairs with a non-zero difference
  double w_plus = 0, w_minus = 0;  // rank sums of positive and negative differences (x - y)
  double p_value = 1;              // two-sided; exact for n <= 25 without ties, normal approximation otherwise
  double z = 0;                    // of the normal approximation (0 when exact)
  double effect = 0;               // matched-pairs rank-biserial correlation (w_plus - w_minus) / (w_plus + w_minus)
  bool exact = false;
};

// Paired samples x and y (same length). Zero differences are dropped (Wilcoxon's method).
WilcoxonResult wilcoxonSignedRank(const std::vector<double>& x, const std::vector<double>& y);

}  // namespace bench
