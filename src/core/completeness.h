#pragma once
// Scores that do not reward losing track (docs/metrics.md, "Completeness"): the ETH3D SLAM
// benchmark's ATE, for which the estimate is interpolated at every frame that has ground truth and
// lost frames are filled with the last (or first) tracked pose; and the share of all frames whose
// own estimate is within each error threshold. Numerics only.
#include <vector>

#include "src/core/geometry.h"
#include "src/core/trajectory.h"

namespace bench {

// The estimate's pose at each of `stamps`: lerp of positions and slerp of rotations between the
// estimate's neighbours; before its first or after its last pose, that pose (no extrapolation).
// Requires stamps on the estimate.
std::vector<Pose> posesAtStamps(const Trajectory& est, const std::vector<double>& stamps);

struct Completeness {
  std::size_t frames = 0;  // frames with ground truth
  std::size_t filled = 0;  // of them, without an estimate within max_diff (filled by interpolation / the last pose)
  double ate_rmse = 0;     // after the alignment fitted on all frames
  Sim3 alignment;
};
// `with_scale`/`align`: as the evaluation's alignment. gt must have stamps.
Completeness eth3dCompleteness(const Trajectory& gt, const Trajectory& est, bool align, bool with_scale, double max_diff);

// Share of `frames` whose error (metres, one per registered frame) is at most each threshold.
std::vector<double> coverageAt(const std::vector<double>& errors, std::size_t frames, const std::vector<double>& thresholds);

}  // namespace bench
