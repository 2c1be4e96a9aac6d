#pragma once
// Constant rotations between two sets of orientations, and the averages of rotations they are
// fitted with. Two kinds (docs/metrics.md, "Rotation offsets"):
//   world side:  gt_i ~ W est_i   (the alignment's rotation, fitted on orientations instead of positions)
//   camera side: gt_i ~ est_i X   (an extrinsic between the estimated camera and the body frame the
//                                   ground truth is given in, e.g. colour vs depth camera)
// Both are robust averages (geodesic L1 on SO(3)): a minority of broken poses does not move them.
#include <vector>

#include "src/core/geometry.h"

namespace bench {

constexpr std::size_t kMaxOffsetPoses = 2000;

// The rotation closest to the arithmetic mean of `r` (chordal L2 mean). Requires a non-empty set.
Mat3 chordalMean(const std::vector<Mat3>& r);
// The geodesic L1 mean (the rotation minimising the sum of angles to `r`), by Weiszfeld steps on
// SO(3) from the chordal mean. Robust: up to nearly half of `r` far away moves it little.
Mat3 robustRotationMean(const std::vector<Mat3>& r);

// W minimising sum angle(gt_i, W est_i), and X minimising sum angle(gt_i, est_i X), fitted on at
// most kMaxOffsetPoses poses spread evenly over the trajectory (a constant needs no more; it keeps
// the evaluation of long trajectories fast).
Mat3 worldRotationOffset(const std::vector<Mat3>& est, const std::vector<Mat3>& gt);
Mat3 cameraRotationOffset(const std::vector<Mat3>& est, const std::vector<Mat3>& gt);

// Both at once (gt_i ~ W est_i X), by alternating the two fits (on the same poses). With few
// distinct orientations W and X trade off against each other (one fixes the other): only their
// joint effect, the residual, is meaningful then.
struct BothOffsets {
  Mat3 world = Mat3::Identity(), camera = Mat3::Identity();
};
BothOffsets bothRotationOffsets(const std::vector<Mat3>& est, const std::vector<Mat3>& gt);

// Mean angle (radians) between gt_i and W est_i X.
double meanAngle(const std::vector<Mat3>& est, const std::vector<Mat3>& gt, const Mat3& world = Mat3::Identity(),
                 const Mat3& camera = Mat3::Identity());

}  // namespace bench
