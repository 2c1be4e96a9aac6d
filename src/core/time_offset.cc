#include "src/core/time_offset.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "src/core/geometry.h"

namespace bench {
namespace {

// The aligned position rmse of the estimate against the ground truth interpolated at the
// estimate's stamps + offset; `used` the poses inside the ground truth's span (NaN when too few).
double rmseAt(const Trajectory& gt, const Trajectory& est, double offset, bool align, bool with_scale, std::size_t min_used, std::size_t* used) {
  Eigen::Matrix3Xd x(3, static_cast<Eigen::Index>(est.size())), y(3, static_cast<Eigen::Index>(est.size()));
  Eigen::Index k = 0;
  for (std::size_t i = 0; i < est.size(); ++i) {
    const double t = est.stamps[i] + offset;
    if (t < gt.stamps.front() || t > gt.stamps.back()) continue;
    const std::size_t j1 =
        std::max<std::size_t>(1, static_cast<std::size_t>(std::lower_bound(gt.stamps.begin(), gt.stamps.end(), t) - gt.stamps.begin()));
    const std::size_t j = j1 - 1;
    const double span = gt.stamps[j1] - gt.stamps[j];
    const double f = span > 0 ? std::clamp((t - gt.stamps[j]) / span, 0.0, 1.0) : 0.0;
    y.col(k) = (1 - f) * gt.position(j) + f * gt.position(j1);
    x.col(k) = est.position(i);
    ++k;
  }
  if (used) *used = static_cast<std::size_t>(k);
  if (static_cast<std::size_t>(k) < min_used) return std::numeric_limits<double>::quiet_NaN();
  x.conservativeResize(3, k);
  y.conservativeResize(3, k);
  Sim3 T;
  if (align) {
    try {
      T = umeyamaAlignment(x, y, with_scale);
    } catch (const std::invalid_argument&) {
      return std::numeric_limits<double>::quiet_NaN();
    }
  }
  double s = 0;
  for (Eigen::Index c = 0; c < k; ++c) s += (T.apply(Vec3(x.col(c))) - y.col(c)).squaredNorm();
  return std::sqrt(s / static_cast<double>(k));
}

}  // namespace

OffsetSearch estimateTimeOffset(const Trajectory& gt, const Trajectory& est_all, const OffsetSearchOptions& o) {
  if (!gt.hasStamps() || !est_all.hasStamps()) throw std::invalid_argument("a time offset needs stamps on both trajectories");
  if (gt.size() < 2 || est_all.size() < 3) throw std::invalid_argument("a time offset needs at least 2 ground-truth and 3 estimated poses");
  // A constant needs no more than kMaxOffsetSamples poses, evenly spread (long trajectories stay fast).
  constexpr std::size_t kMaxOffsetSamples = 5000;
  Trajectory sampled;
  if (est_all.size() > kMaxOffsetSamples) {
    for (std::size_t k = 0; k < kMaxOffsetSamples; ++k) {
      const std::size_t i = k * (est_all.size() - 1) / (kMaxOffsetSamples - 1);
      sampled.push(est_all.stamps[i], est_all.poses[i]);
    }
  }
  const Trajectory& est = est_all.size() > kMaxOffsetSamples ? sampled : est_all;
  if (!(o.range > 0) || !std::isfinite(o.range)) throw std::invalid_argument("offset_range must be a positive number of seconds");
  std::vector<double> dt;  // the frame period of the estimate itself, not of the sample
  for (std::size_t i = 1; i < est_all.size(); ++i) dt.push_back(est_all.stamps[i] - est_all.stamps[i - 1]);
  std::nth_element(dt.begin(), dt.begin() + static_cast<long>(dt.size() / 2), dt.end());
  const double period = dt[dt.size() / 2];
  double step = period > 0 ? period / 2 : o.range / 100;
  step = std::max(step, o.range / 2000);
  const std::size_t min_used = std::max<std::size_t>(3, est.size() / 2);
  OffsetSearch r;
  double best = std::numeric_limits<double>::infinity();
  long best_k = 0;
  const long half = static_cast<long>(std::ceil(o.range / step));
  for (long k = -half; k <= half; ++k) {
    const double off = std::clamp(static_cast<double>(k) * step, -o.range, o.range);
    const double e = rmseAt(gt, est, off, o.align, o.with_scale, min_used, nullptr);
    if (!std::isfinite(e)) continue;
    r.curve.emplace_back(off, e);
    if (e < best) {
      best = e;
      best_k = k;
    }
  }
  if (r.curve.empty())
    throw std::invalid_argument("no offset within ±" + std::to_string(o.range) + " s keeps half of the estimate inside the ground truth's time span");
  // Golden-section search between the neighbours of the best grid point.
  double a = std::max(-o.range, (static_cast<double>(best_k) - 1) * step), b = std::min(o.range, (static_cast<double>(best_k) + 1) * step);
  const double g = (std::sqrt(5.0) - 1) / 2;
  auto f = [&](double off) {
    const double e = rmseAt(gt, est, off, o.align, o.with_scale, min_used, nullptr);
    return std::isfinite(e) ? e : std::numeric_limits<double>::infinity();
  };
  double c = b - g * (b - a), d = a + g * (b - a), fc = f(c), fd = f(d);
  for (int it = 0; it < 60 && b - a > 1e-7; ++it) {
    if (fc < fd) {
      b = d;
      d = c;
      fd = fc;
      c = b - g * (b - a);
      fc = f(c);
    } else {
      a = c;
      c = d;
      fc = fd;
      d = a + g * (b - a);
      fd = f(d);
    }
  }
  const double refined = (a + b) / 2, fr = f(refined);
  r.offset = fr <= best ? refined : static_cast<double>(best_k) * step;
  r.rmse = std::min(fr, best);
  rmseAt(gt, est_all, r.offset, o.align, o.with_scale, 0, &r.used);
  return r;
}

}  // namespace bench
