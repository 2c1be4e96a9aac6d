#include "src/core/pose_auc.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "src/core/geometry.h"

namespace bench {

std::vector<double> aucPercent(const std::vector<double>& errors_in, const std::vector<double>& thresholds, double min_error) {
  if (errors_in.empty()) throw std::invalid_argument("no errors to measure an AUC on");
  std::vector<double> e = errors_in;
  std::sort(e.begin(), e.end());
  const double n = static_cast<double>(e.size());
  // The curve's points (error, recall).
  std::vector<double> ex, ry;
  if (min_error > 0) {
    const std::size_t k = static_cast<std::size_t>(std::upper_bound(e.begin(), e.end(), min_error) - e.begin());
    ex = {0.0, min_error};
    ry = {static_cast<double>(k) / n, static_cast<double>(k) / n};
    for (std::size_t i = k; i < e.size(); ++i) {
      ex.push_back(e[i]);
      ry.push_back(static_cast<double>(i + 1) / n);
    }
  } else {
    ex = {0.0};
    ry = {0.0};
    for (std::size_t i = 0; i < e.size(); ++i) {
      ex.push_back(e[i]);
      ry.push_back(static_cast<double>(i + 1) / n);
    }
  }
  std::vector<double> out;
  for (double t : thresholds) {
    if (!(t > 0)) throw std::invalid_argument("AUC thresholds must be positive");
    // The points with error <= t, then the last recall carried to t; trapezoids, over t.
    const std::size_t last = static_cast<std::size_t>(std::upper_bound(ex.begin(), ex.end(), t) - ex.begin());
    double area = 0;
    for (std::size_t i = 1; i < last; ++i) area += (ex[i] - ex[i - 1]) * (ry[i] + ry[i - 1]) / 2;
    if (last > 0) area += (t - ex[last - 1]) * ry[last - 1];
    out.push_back(100.0 * area / t);
  }
  return out;
}

std::vector<double> recallPercent(const std::vector<double>& errors, const std::vector<double>& thresholds) {
  std::vector<double> out;
  for (double t : thresholds) {
    std::size_t k = 0;
    for (double x : errors) k += x <= t;
    out.push_back(errors.empty() ? 0.0 : 100.0 * static_cast<double>(k) / static_cast<double>(errors.size()));
  }
  return out;
}

namespace {
// atan2 of the cross and dot products: exact near 0 and 180 degrees (acos of the cosine is not).
double angleDeg(const Vec3& a, const Vec3& b) { return std::atan2(a.cross(b).norm(), a.dot(b)) * 180.0 / M_PI; }
}  // namespace

PoseAuc poseAuc(const Trajectory& gt, const Trajectory& est, std::size_t expected, const std::vector<double>& abs_t, const std::vector<double>& rel_t,
                double min_baseline) {
  if (gt.size() != est.size()) throw std::invalid_argument("pose AUC: the trajectories are not matched pose for pose");
  PoseAuc r;
  r.registered = gt.size();
  r.frames = std::max(expected, gt.size());
  r.abs_thresholds_m = abs_t;
  r.rel_thresholds_deg = rel_t;
  std::vector<double> abs;
  for (std::size_t i = 0; i < gt.size(); ++i) abs.push_back((gt.position(i) - est.position(i)).norm());
  abs.resize(r.frames, std::numeric_limits<double>::infinity());  // not registered: never within a threshold
  r.abs_auc = aucPercent(abs, abs_t);
  r.abs_recall = recallPercent(abs, abs_t);
  if (r.frames > kMaxAucFrames || r.frames < 2) return r;
  std::vector<double> rel;
  rel.reserve(r.frames * (r.frames - 1));
  for (std::size_t i = 0; i < gt.size(); ++i)
    for (std::size_t j = 0; j < gt.size(); ++j) {
      if (i == j) continue;
      // target-from-source = cam_j^-1 cam_i (camera-to-world poses), for both trajectories.
      const Pose g = relativePose(gt.poses[j], gt.poses[i]), e = relativePose(est.poses[j], est.poses[i]);
      const double dR = rotationAngle(Mat3(e.block<3, 3>(0, 0).transpose() * g.block<3, 3>(0, 0))) * 180.0 / M_PI;
      const Vec3 tg = g.block<3, 1>(0, 3), te = e.block<3, 1>(0, 3);
      // A ground-truth baseline too short to have a direction measures rotation only; an estimate
      // with no baseline where the ground truth has one has no direction: the worst.
      const double dt = tg.norm() < std::max(min_baseline, 1e-12) ? 0.0 : te.norm() < 1e-12 ? 180.0 : angleDeg(te, tg);
      rel.push_back(std::max(dt, dR));
    }
  rel.resize(r.frames * (r.frames - 1), 180.0);  // pairs with an unregistered frame
  r.pairs = rel.size();
  r.rel_auc = aucPercent(rel, rel_t);
  r.rel_recall = recallPercent(rel, rel_t);
  return r;
}

}  // namespace bench
