#include "src/core/completeness.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace bench {

std::vector<Pose> posesAtStamps(const Trajectory& est, const std::vector<double>& stamps) {
  if (est.empty() || !est.hasStamps()) throw std::invalid_argument("the estimate needs stamps to be interpolated");
  std::vector<Pose> out;
  out.reserve(stamps.size());
  for (double t : stamps) {
    const auto it = std::upper_bound(est.stamps.begin(), est.stamps.end(), t);
    if (it == est.stamps.begin()) {
      out.push_back(est.poses.front());
      continue;
    }
    if (it == est.stamps.end()) {
      out.push_back(est.poses.back());
      continue;
    }
    const std::size_t j = static_cast<std::size_t>(it - est.stamps.begin()), i = j - 1;
    const double span = est.stamps[j] - est.stamps[i];
    const double f = span > 0 ? std::clamp((t - est.stamps[i]) / span, 0.0, 1.0) : 0.0;
    const Eigen::Quaterniond qa(Mat3(est.poses[i].block<3, 3>(0, 0))), qb(Mat3(est.poses[j].block<3, 3>(0, 0)));
    const Vec3 p = (1 - f) * est.position(i) + f * est.position(j);
    out.push_back(makePose(qa.normalized().slerp(f, qb.normalized()).toRotationMatrix(), p));
  }
  return out;
}

Completeness eth3dCompleteness(const Trajectory& gt, const Trajectory& est, bool align, bool with_scale, double max_diff) {
  if (!gt.hasStamps()) throw std::invalid_argument("completeness needs stamps on the ground truth");
  Completeness c;
  c.frames = gt.size();
  const std::vector<Pose> filled = posesAtStamps(est, gt.stamps);
  Eigen::Matrix3Xd x(3, static_cast<Eigen::Index>(gt.size())), y(3, static_cast<Eigen::Index>(gt.size()));
  for (std::size_t i = 0; i < gt.size(); ++i) {
    x.col(static_cast<Eigen::Index>(i)) = filled[i].block<3, 1>(0, 3);
    y.col(static_cast<Eigen::Index>(i)) = gt.position(i);
    // A frame counts as filled when no estimate pose is within max_diff of its stamp.
    const auto it = std::lower_bound(est.stamps.begin(), est.stamps.end(), gt.stamps[i] - max_diff);
    if (it == est.stamps.end() || *it > gt.stamps[i] + max_diff) ++c.filled;
  }
  if (align && gt.size() >= 3) c.alignment = umeyamaAlignment(x, y, with_scale);
  double s = 0;
  for (Eigen::Index i = 0; i < x.cols(); ++i) s += (c.alignment.apply(Vec3(x.col(i))) - y.col(i)).squaredNorm();
  c.ate_rmse = x.cols() ? std::sqrt(s / static_cast<double>(x.cols())) : 0.0;
  return c;
}

std::vector<double> coverageAt(const std::vector<double>& errors, std::size_t frames, const std::vector<double>& thresholds) {
  std::vector<double> out;
  for (double t : thresholds) {
    std::size_t k = 0;
    for (double e : errors) k += e <= t;
    out.push_back(frames ? static_cast<double>(k) / static_cast<double>(frames) : 0.0);
  }
  return out;
}

}  // namespace bench
