#include "src/sfm/initial_pair.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numeric>

namespace bench {

std::vector<std::size_t> initialPairCandidates(const std::vector<VerifiedPair>& pairs, const InitialPairOptions& o) {
  std::vector<std::size_t> order(pairs.size());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](std::size_t x, std::size_t y) { return pairs[x].matches.size() > pairs[y].matches.size(); });
  std::vector<std::size_t> out;
  for (std::size_t k = 0; k < order.size(); ++k) {
    if (static_cast<int>(pairs[order[k]].matches.size()) < o.min_matches) break;
    out.push_back(order[k]);
  }
  return out;
}

double medianParallaxDeg(const TwoViewResult& tv, const std::vector<cv::Point2f>& a, const std::vector<cv::Point2f>& b, const Intrinsics& K) {
  if (!tv.ok || tv.inliers.empty()) return 0;
  std::vector<double> angles;
  for (int i : tv.inliers) {
    const std::size_t k = static_cast<std::size_t>(i);
    const Vec3 ra = tv.second_from_first.R * K.ray(a[k].x, a[k].y), rb = K.ray(b[k].x, b[k].y);
    angles.push_back(std::atan2(ra.cross(rb).norm(), ra.dot(rb)) * 180.0 / M_PI);
  }
  std::nth_element(angles.begin(), angles.begin() + static_cast<std::ptrdiff_t>(angles.size() / 2), angles.end());
  return angles[angles.size() / 2];
}

bool lacksBaseline(const TwoViewResult& tv, double parallax_deg, double min_angle_deg) {
  return (tv.has_pose && !tv.ok) || (tv.ok && parallax_deg < min_angle_deg);
}

std::string initialPairRejection(const TwoViewResult& tv, double parallax_deg, const InitialPairOptions& o) {
  if (!tv.ok && tv.has_pose) return "no inlier in front of both cameras within 50 baselines (too little baseline)";
  if (!tv.ok) return "no essential matrix";
  if (static_cast<int>(tv.inliers.size()) < o.min_inliers)
    return std::to_string(tv.inliers.size()) + " inliers (fewer than " + std::to_string(o.min_inliers) + ")";
  if (tv.homography_inliers > o.max_homography_ratio * static_cast<double>(tv.inliers.size()))
    return "a homography explains " + std::to_string(tv.homography_inliers) + " of the " + std::to_string(tv.inliers.size()) +
           " inliers: too planar, or too little baseline";
  if (parallax_deg < o.min_parallax_deg) {
    char b[160];
    std::snprintf(b, sizeof b, "its inliers' rays meet at a median %.2f deg (less than init_min_parallax_deg, %g)", parallax_deg, o.min_parallax_deg);
    return b;
  }
  return "";
}

}  // namespace bench
