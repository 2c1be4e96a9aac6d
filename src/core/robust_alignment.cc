#include "src/core/robust_alignment.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <stdexcept>
#include <string>

#include "src/core/enum_names.h"

namespace bench {
namespace {
constexpr double kMadToSigma = 1.4826;
const EnumName<RobustMethod> kRobustMethods[] = {{RobustMethod::None, "none"}, {RobustMethod::Ransac, "ransac"}, {RobustMethod::Huber, "huber"}};

std::vector<double> residuals(const Sim3& T, const Eigen::Matrix3Xd& x, const Eigen::Matrix3Xd& y) {
  std::vector<double> r(static_cast<std::size_t>(x.cols()));
  for (Eigen::Index i = 0; i < x.cols(); ++i) r[static_cast<std::size_t>(i)] = (T.apply(Vec3(x.col(i))) - y.col(i)).norm();
  return r;
}
double median(std::vector<double> v) {
  const std::size_t m = v.size() / 2;
  std::nth_element(v.begin(), v.begin() + static_cast<long>(m), v.end());
  return v[m];
}
// The fit on the points marked true.
Sim3 fitOn(const Eigen::Matrix3Xd& x, const Eigen::Matrix3Xd& y, const std::vector<bool>& use, bool with_scale) {
  std::vector<double> w(use.size());
  for (std::size_t i = 0; i < use.size(); ++i) w[i] = use[i] ? 1.0 : 0.0;
  return weightedUmeyama(x, y, w, with_scale);
}
}  // namespace

const char* toString(RobustMethod m) { return enumName(kRobustMethods, m); }
RobustMethod parseRobustMethod(const std::string& s) { return parseEnum(kRobustMethods, s, "alignment_robust"); }

Sim3 weightedUmeyama(const Eigen::Matrix3Xd& x, const Eigen::Matrix3Xd& y, const std::vector<double>& w, bool with_scale) {
  if (x.cols() != y.cols() || static_cast<std::size_t>(x.cols()) != w.size()) throw std::invalid_argument("umeyama: point sets differ in size");
  double W = 0;
  Vec3 mx = Vec3::Zero(), my = Vec3::Zero();
  for (Eigen::Index i = 0; i < x.cols(); ++i) {
    const double wi = w[static_cast<std::size_t>(i)];
    if (!(wi >= 0)) throw std::invalid_argument("umeyama: weights must be non-negative");
    W += wi;
    mx += wi * x.col(i);
    my += wi * y.col(i);
  }
  if (!(W > 0)) throw std::invalid_argument("umeyama: no point has weight");
  mx /= W;
  my /= W;
  Mat3 cov = Mat3::Zero();
  double sx = 0, sy = 0;
  for (Eigen::Index i = 0; i < x.cols(); ++i) {
    const double wi = w[static_cast<std::size_t>(i)] / W;
    const Vec3 a = x.col(i) - mx, b = y.col(i) - my;
    cov += wi * b * a.transpose();
    sx += wi * a.squaredNorm();
    sy += wi * b.squaredNorm();
  }
  if (!(sy > 1e-20 * std::max(1.0, my.squaredNorm())))
    throw std::invalid_argument("the ground-truth positions are all in one place: the alignment is undefined");
  if (with_scale && !(sx > 1e-20 * std::max(1.0, mx.squaredNorm())))
    throw std::invalid_argument("the estimated positions are all in one place: the scale of a sim3 alignment is undefined");
  Eigen::JacobiSVD<Mat3> svd(cov, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Mat3 S = Mat3::Identity();
  if (svd.matrixU().determinant() * svd.matrixV().determinant() < 0.0) S(2, 2) = -1.0;
  Sim3 out;
  out.R = svd.matrixU() * S * svd.matrixV().transpose();
  if (with_scale) out.s = (svd.singularValues().asDiagonal() * S).trace() / sx;
  out.t = my - out.s * (out.R * mx);
  return out;
}

RobustAlignment robustAlignment(const Eigen::Matrix3Xd& x, const Eigen::Matrix3Xd& y, bool with_scale, const RobustOptions& o) {
  const std::size_t n = static_cast<std::size_t>(x.cols());
  if (n < 3) throw std::invalid_argument("robust alignment needs at least 3 matched poses");
  if (!(o.threshold >= 0) || !std::isfinite(o.threshold)) throw std::invalid_argument("alignment threshold must be a non-negative number of metres");
  RobustAlignment out;
  if (o.method == RobustMethod::None) {
    out.transform = umeyamaAlignment(x, y, with_scale);
    out.inliers.assign(n, true);
    out.n_inliers = n;
    return out;
  }
  // Hypotheses from minimal samples, scored by their median residual (least median of squares):
  // no threshold is needed to find the majority.
  std::mt19937_64 rng(o.seed);
  std::uniform_int_distribution<std::size_t> pick(0, n - 1);
  // Hypotheses are scored on at most kScorePoints points (the median of a random subset of
  // 2000 is within a few percent of the whole's); the final fits use every point.
  constexpr std::size_t kScorePoints = 2000;
  Eigen::Matrix3Xd xm = x, ym = y;
  if (n > kScorePoints) {
    xm.resize(3, kScorePoints);
    ym.resize(3, kScorePoints);
    for (std::size_t k = 0; k < kScorePoints; ++k) {
      const std::size_t i = pick(rng);
      xm.col(static_cast<Eigen::Index>(k)) = x.col(static_cast<Eigen::Index>(i));
      ym.col(static_cast<Eigen::Index>(k)) = y.col(static_cast<Eigen::Index>(i));
    }
  }
  Sim3 best = umeyamaAlignment(x, y, with_scale);
  double best_med = median(residuals(best, xm, ym));
  Eigen::Matrix3Xd xs(3, 3), ys(3, 3);
  for (int it = 0; it < o.iterations; ++it) {
    std::size_t a = pick(rng), b = pick(rng), c = pick(rng);
    if (a == b || b == c || a == c) continue;
    xs << x.col(static_cast<Eigen::Index>(a)), x.col(static_cast<Eigen::Index>(b)), x.col(static_cast<Eigen::Index>(c));
    ys << y.col(static_cast<Eigen::Index>(a)), y.col(static_cast<Eigen::Index>(b)), y.col(static_cast<Eigen::Index>(c));
    // A degenerate sample (collinear, or all in one place) fixes no similarity.
    if ((ys.col(1) - ys.col(0)).cross(ys.col(2) - ys.col(0)).norm() < 1e-12 * std::max(1.0, ys.squaredNorm())) continue;
    Sim3 h;
    try {
      h = umeyamaAlignment(xs, ys, with_scale);
    } catch (const std::invalid_argument&) {
      continue;
    }
    const double med = median(residuals(h, xm, ym));
    if (med < best_med) {
      best_med = med;
      best = h;
    }
  }
  const double sigma = kMadToSigma * best_med;
  out.threshold = o.threshold > 0 ? o.threshold : (o.method == RobustMethod::Ransac ? 3.0 : 1.345) * sigma;
  if (o.threshold <= 0) {
    // A threshold from the data is never below what the coordinates resolve: residuals of an exact
    // majority are rounding (1e-16 of the coordinates), and a threshold of a few of them would call
    // half of a perfect estimate outliers. 1e-9 of the ground truth's extent: nine decimals of a
    // metre-sized trajectory, more than any file holds.
    const Vec3 lo = y.rowwise().minCoeff(), hi = y.rowwise().maxCoeff();
    out.threshold = std::max(out.threshold, kRobustThresholdFloor * std::max((hi - lo).norm(), 1e-300));
  }
  if (o.method == RobustMethod::Ransac) {
    // Refit on the inliers until they no longer change.
    Sim3 T = best;
    std::vector<bool> in(n);
    for (int round = 0; round < 10; ++round) {
      const std::vector<double> r = residuals(T, x, y);
      std::vector<bool> next(n);
      std::size_t k = 0;
      for (std::size_t i = 0; i < n; ++i) k += (next[i] = r[i] <= out.threshold);
      if (k < 3 || next == in) break;
      in = next;
      T = fitOn(x, y, in, with_scale);
    }
    out.transform = T;
  } else {
    // Iteratively reweighted Umeyama, Huber weights min(1, k / r), from the least-median fit.
    Sim3 T = best;
    for (int round = 0; round < 50; ++round) {
      const std::vector<double> r = residuals(T, x, y);
      std::vector<double> w(n);
      for (std::size_t i = 0; i < n; ++i) w[i] = r[i] <= out.threshold ? 1.0 : out.threshold / r[i];
      const Sim3 next = weightedUmeyama(x, y, w, with_scale);
      const double change = (next.t - T.t).norm() + (next.R - T.R).norm() + std::abs(next.s - T.s);
      T = next;
      if (change < 1e-12) break;
    }
    out.transform = T;
  }
  const std::vector<double> r = residuals(out.transform, x, y);
  out.inliers.resize(n);
  for (std::size_t i = 0; i < n; ++i) out.n_inliers += (out.inliers[i] = r[i] <= out.threshold);
  // No consensus is no result: a fit that fewer than 3 poses (the least a similarity needs) agree
  // with is the least-median hypothesis, not an alignment of the trajectory.
  if (out.n_inliers < 3) {
    char b[300];
    std::snprintf(b, sizeof b,
                  "alignment_robust: %s found no consensus: %zu of %zu poses lie within its threshold of %.6g m (set robust_threshold, "
                  "or the trajectory has no majority that one alignment explains)",
                  toString(o.method), out.n_inliers, n, out.threshold);
    throw std::invalid_argument(b);
  }
  return out;
}

}  // namespace bench
