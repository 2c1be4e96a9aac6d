#include "src/core/noise_model.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "src/core/stats.h"

namespace bench {

namespace {
constexpr double kMadToSigma = 1.4826;  // a normal distribution's sigma per MAD
constexpr double kModeGap = 4.0;        // two groups: the gap between them over the spread inside each

double med(const std::vector<double>& v) { return percentile(v, 50); }
}  // namespace

double medianAbsoluteDeviation(const std::vector<double>& v) {
  if (v.empty()) throw std::invalid_argument("medianAbsoluteDeviation: no values");
  const double m = med(v);
  std::vector<double> d;
  d.reserve(v.size());
  for (double x : v) d.push_back(std::abs(x - m));
  return med(d);
}

double robustSigma(const std::vector<double>& v) { return kMadToSigma * medianAbsoluteDeviation(v); }

NoiseModel fitNoise(const std::vector<double>& history) {
  NoiseModel m;
  m.points = static_cast<int>(history.size());
  if (history.empty()) return m;
  for (double x : history)
    if (!std::isfinite(x)) throw std::invalid_argument("fitNoise: a value is not finite");
  m.centre = med(history);
  m.sigma = robustSigma(history);
  if (history.size() < 4) return m;

  // Two groups: the widest gap in the sorted values, each side at least two values, the gap
  // more than kModeGap x the larger spread inside them (and not a gap within rounding).
  std::vector<double> sorted = history;
  std::sort(sorted.begin(), sorted.end());
  double best_ratio = 0;
  std::size_t best = 0;
  for (std::size_t i = 2; i + 2 <= sorted.size(); ++i) {
    const std::vector<double> lo(sorted.begin(), sorted.begin() + static_cast<long>(i)), hi(sorted.begin() + static_cast<long>(i), sorted.end());
    const double spread = kMadToSigma * std::max(medianAbsoluteDeviation(lo), medianAbsoluteDeviation(hi));
    const double gap = sorted[i] - sorted[i - 1];
    const double tiny = 1e-9 * std::max(std::abs(sorted.front()), std::abs(sorted.back()));
    if (gap <= tiny) continue;
    const double ratio = spread > 0 ? gap / spread : std::numeric_limits<double>::infinity();
    if (ratio > best_ratio) {
      best_ratio = ratio;
      best = i;
    }
  }
  if (best == 0 || best_ratio <= kModeGap) return m;
  const double cut = 0.5 * (sorted[best - 1] + sorted[best]);
  std::vector<double> lo(sorted.begin(), sorted.begin() + static_cast<long>(best)), hi(sorted.begin() + static_cast<long>(best), sorted.end());
  m.low = med(lo);
  m.high = med(hi);
  m.low_n = static_cast<int>(lo.size());
  m.high_n = static_cast<int>(hi.size());
  // In time: one switch between the groups is a step, more are two modes.
  int switches = 0;
  int at = -1;
  for (std::size_t i = 1; i < history.size(); ++i)
    if ((history[i] > cut) != (history[i - 1] > cut)) {
      ++switches;
      at = static_cast<int>(i);
    }
  if (switches >= 2) {
    m.bimodal = true;
    return m;
  }
  m.step = true;
  m.step_at = at;
  // The noise within the groups; the reference is where the cell is now.
  const std::vector<double> before(history.begin(), history.begin() + at), after(history.begin() + at, history.end());
  m.sigma = kMadToSigma * std::max(medianAbsoluteDeviation(before), medianAbsoluteDeviation(after));
  m.centre = med(after);
  return m;
}

double noiseZ(double delta, const NoiseModel& m) {
  if (delta == 0) return 0;
  if (m.sigma <= 0) return std::numeric_limits<double>::infinity();
  return std::abs(delta) / m.sigma;
}

bool repeatsDisagree(const std::vector<double>& repeats, double floor) {
  if (repeats.size() < 2) return false;
  const auto [lo, hi] = std::minmax_element(repeats.begin(), repeats.end());
  return *lo > 0 && *hi > 2 * *lo && *hi - *lo > floor;
}

}  // namespace bench
