#pragma once
// Alignment that a minority of gross errors cannot pull away (docs/metrics.md, "Robust
// alignment"): RANSAC over minimal 3-point Umeyama fits, and Umeyama reweighted with Huber's
// weight. Numerics only.
#include <cstdint>
#include <vector>

#include "src/core/geometry.h"

namespace bench {

enum class RobustMethod { None, Ransac, Huber };

// The smallest threshold taken from the data, relative to the ground truth's extent (the
// coordinates' resolution; robust_alignment.cc says why).
constexpr double kRobustThresholdFloor = 1e-9;

struct RobustOptions {
  RobustMethod method = RobustMethod::None;
  // Inlier threshold (RANSAC) or Huber's k, in metres of the ground truth; 0: from the data,
  // 3 (RANSAC) or 1.345 (Huber) robust standard deviations of the residuals (1.4826 x their
  // median about the best least-median fit).
  double threshold = 0;
  int iterations = 1000;  // RANSAC hypotheses
  std::uint64_t seed = 1;
};

struct RobustAlignment {
  Sim3 transform;
  std::vector<bool> inliers;  // per point: within the threshold (Huber: at full weight)
  std::size_t n_inliers = 0;
  double threshold = 0;  // the one used, metres
};

// Weighted least-squares similarity (Umeyama with weights >= 0; all-equal weights give
// umeyamaAlignment's answer). Throws like umeyamaAlignment.
Sim3 weightedUmeyama(const Eigen::Matrix3Xd& x, const Eigen::Matrix3Xd& y, const std::vector<double>& w, bool with_scale);

// x (estimate) onto y (ground truth). Needs at least 3 points; method None is plain Umeyama with
// every point an inlier. Throws std::invalid_argument when fewer than 3 points are inliers (no
// consensus: never a result).
RobustAlignment robustAlignment(const Eigen::Matrix3Xd& x, const Eigen::Matrix3Xd& y, bool with_scale, const RobustOptions& o);

const char* toString(RobustMethod m);
RobustMethod parseRobustMethod(const std::string& s);  // none | ransac | huber

}  // namespace bench
