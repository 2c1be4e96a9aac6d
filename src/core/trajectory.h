#pragma once
// A trajectory: poses (camera-to-world, 4x4) with optional timestamps. No I/O here.
#include <cstddef>
#include <string>
#include <vector>

#include "src/core/geometry.h"

namespace bench {

struct Trajectory {
  std::vector<double> stamps;  // seconds; empty when the trajectory has none (e.g. KITTI)
  std::vector<Pose> poses;

  bool hasStamps() const { return !stamps.empty(); }
  std::size_t size() const { return poses.size(); }
  bool empty() const { return poses.empty(); }
  Vec3 position(std::size_t i) const { return poses[i].block<3, 1>(0, 3); }
  void push(double stamp, const Pose& p) {
    stamps.push_back(stamp);
    poses.push_back(p);
  }
  // Keeps the given indices, in order.
  Trajectory subset(const std::vector<std::size_t>& idx) const;
  // Positions as a 3xN matrix.
  Eigen::Matrix3Xd positions() const;
};

// Checks that poses are finite and stamps non-decreasing (real ground-truth files repeat a stamp
// now and then; the reference evaluator keeps such poses, and so do we: see countDuplicateStamps). Returns the index of the first
// offending pose and a reason, or -1 when the trajectory is well formed.
struct TrajectoryProblem {
  long index = -1;
  std::string reason;
  bool ok() const { return index < 0; }
};
TrajectoryProblem checkTrajectory(const Trajectory& t);

std::size_t countDuplicateStamps(const Trajectory& t);

// Cumulative path length along the positions (first entry 0).
std::vector<double> pathLengths(const Trajectory& t);

}  // namespace bench
