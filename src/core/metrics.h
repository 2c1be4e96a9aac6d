#pragma once
// Error metrics on associated, aligned trajectory pairs (same length, index i <-> i).
#include <cstddef>
#include <utility>
#include <vector>

#include "src/core/trajectory.h"

namespace bench {

// Absolute pose error per pose: |t_gt - t_est|, angle of R_gt^T R_est, and the yaw/pitch/roll of
// that error rotation (absolute values, radians).
struct PoseErrors {
  std::vector<double> translation;
  std::vector<double> rotation;          // radians
  std::vector<double> yaw, pitch, roll;  // radians, absolute
};
PoseErrors absolutePoseErrors(const Trajectory& gt, const Trajectory& est);

enum class DeltaUnit { Frames, Meters };

struct RpeOptions {
  double delta = 1.0;
  DeltaUnit unit = DeltaUnit::Frames;
  bool all_pairs = false;
  double rel_tol = 0.1;  // metres mode, all pairs: keep a pair within rel_tol * delta of delta
};

// Index pairs (i, j) along `poses` as the reference evaluator selects them.
std::vector<std::pair<std::size_t, std::size_t>> rpePairs(const Trajectory& t, const RpeOptions& o);

struct RelativeErrors {
  std::vector<std::pair<std::size_t, std::size_t>> pairs;
  std::vector<double> translation;  // metres
  std::vector<double> rotation;     // radians
};
// E = (Q_i^-1 Q_j)^-1 (P_i^-1 P_j), Q ground truth, P estimate; pairs chosen on the estimate.
RelativeErrors relativePoseErrors(const Trajectory& gt, const Trajectory& est, const RpeOptions& o);

// Relative error over sub-trajectories of a given length (rpg_trajectory_evaluation's relative
// error, its "initial_pose" definition): for each start i the end j whose ground-truth path
// length from i is closest to `length` (kept within 0.2 x length), E = (Q_i^-1 Q_j)^-1 (P_i^-1 P_j)
// on the aligned estimate (so with the alignment's scale); per pair the translation |t(E)| (m and %
// of `length`), the rotation angle of E and the yaw of E turned into the world frame by R(P_j)
// (Z-Y-X), in degrees.
struct SubtrajectoryErrors {
  double length = 0;
  std::size_t pairs = 0;
  std::vector<double> translation, translation_percent, rotation_deg, yaw_deg;
};
SubtrajectoryErrors subtrajectoryErrors(const Trajectory& gt, const Trajectory& est_aligned, double length);
// rpg's default lengths: 10, 20, 30, 40 and 50 % of the ground truth's path length, truncated to
// centimetres.
std::vector<double> defaultSubtrajectoryLengths(const Trajectory& gt);

// KITTI odometry devkit segment metric (no alignment): mean translation error (fraction of
// segment length) and rotation error (rad per metre) over segments starting every `step` frames.
struct SegmentErrors {
  std::size_t segments = 0;
  double translation = 0;  // fraction (x100 for percent)
  double rotation = 0;     // rad / m
};
SegmentErrors kittiSegmentErrors(const Trajectory& gt, const Trajectory& est,
                                 const std::vector<double>& lengths = {100, 200, 300, 400, 500, 600, 700, 800}, std::size_t step = 10);

}  // namespace bench
