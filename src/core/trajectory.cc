#include "src/core/trajectory.h"

#include <cmath>

namespace bench {

Trajectory Trajectory::subset(const std::vector<std::size_t>& idx) const {
  Trajectory out;
  out.poses.reserve(idx.size());
  if (hasStamps()) out.stamps.reserve(idx.size());
  for (std::size_t i : idx) {
    out.poses.push_back(poses[i]);
    if (hasStamps()) out.stamps.push_back(stamps[i]);
  }
  return out;
}

Eigen::Matrix3Xd Trajectory::positions() const {
  Eigen::Matrix3Xd m(3, static_cast<Eigen::Index>(poses.size()));
  for (std::size_t i = 0; i < poses.size(); ++i) m.col(static_cast<Eigen::Index>(i)) = position(i);
  return m;
}

TrajectoryProblem checkTrajectory(const Trajectory& t) {
  for (std::size_t i = 0; i < t.poses.size(); ++i) {
    if (!t.poses[i].allFinite()) return {static_cast<long>(i), "pose is not finite (NaN or Inf)"};
    const std::string r = rotationProblem(t.poses[i].block<3, 3>(0, 0));
    if (!r.empty()) return {static_cast<long>(i), r};
    if (t.hasStamps()) {
      if (!std::isfinite(t.stamps[i])) return {static_cast<long>(i), "timestamp is not finite"};
      if (i > 0 && t.stamps[i] < t.stamps[i - 1]) return {static_cast<long>(i), "timestamps are not sorted"};
    }
  }
  return {};
}

std::vector<double> pathLengths(const Trajectory& t) {
  std::vector<double> d(t.size(), 0.0);
  for (std::size_t i = 1; i < t.size(); ++i) d[i] = d[i - 1] + (t.position(i - 1) - t.position(i)).norm();
  return d;
}

}  // namespace bench

namespace bench {
std::size_t countDuplicateStamps(const Trajectory& t) {
  std::size_t n = 0;
  for (std::size_t i = 1; i < t.stamps.size(); ++i) n += t.stamps[i] == t.stamps[i - 1];
  return n;
}
}  // namespace bench
