#pragma once
// Pose accuracy as COLMAP's reconstruction benchmark reports it (docs/metrics.md, "Pose AUC"):
// recall of images (absolute) or image pairs (relative) within error thresholds, and the area
// under that recall curve up to each threshold. For unordered sets (SfM), where a trajectory's
// ATE says little. Numerics only.
#include <optional>
#include <vector>

#include "src/core/trajectory.h"

namespace bench {

// Area under the recall-vs-error curve from 0 to each threshold, divided by the threshold, in
// percent (COLMAP's compute_auc): errors sorted, recall (k + 1) / n at the k-th, the curve starting
// at (0, 0); errors up to `min_error` (the ground truth's own accuracy) count as 0. Infinite errors
// (images not registered) count in n and are never recalled. Throws on an empty list.
std::vector<double> aucPercent(const std::vector<double>& errors, const std::vector<double>& thresholds, double min_error = 0);
// Share (percent) of the errors at most each threshold.
std::vector<double> recallPercent(const std::vector<double>& errors, const std::vector<double>& thresholds);

struct PoseAuc {
  // absolute: per expected frame the camera-centre error after the alignment (m), inf if not registered
  std::vector<double> abs_thresholds_m, abs_auc, abs_recall;
  std::size_t frames = 0, registered = 0;
  // relative: per ordered pair of expected frames max(angle between the relative translation
  // directions, relative rotation error) in degrees, 180 if either is not registered; no
  // alignment involved. Left out (empty) above kMaxAucFrames frames.
  std::vector<double> rel_thresholds_deg, rel_auc, rel_recall;
  std::size_t pairs = 0;
};
constexpr std::size_t kMaxAucFrames = 2000;
inline const std::vector<double>& defaultAbsThresholds() {
  static const std::vector<double> t = {0.02, 0.05, 0.2, 0.5};
  return t;
}
inline const std::vector<double>& defaultRelThresholds() {
  static const std::vector<double> t = {1, 2, 5, 10};
  return t;
}

// gt and est_aligned: matched poses (index i <-> i); `expected` frames in all (>= matched): the
// others were not registered. `min_baseline`: ground-truth baselines shorter than this measure
// rotation only (COLMAP's min_proj_center_dist).
PoseAuc poseAuc(const Trajectory& gt, const Trajectory& est_aligned, std::size_t expected, const std::vector<double>& abs_thresholds,
                const std::vector<double>& rel_thresholds, double min_baseline = 0);

}  // namespace bench
