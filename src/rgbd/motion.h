#pragma once
// Relative motion between two RGB-D frames: SURF matches (FLANN), 3D points of the reference
// frame against 2D keypoints of the current one by PnP RANSAC, refined on the inliers, then
// (align.enabled) with both frames' depth (depth_alignment.h).
#include "src/features/matching.h"
#include "src/rgbd/depth_alignment.h"
#include "src/rgbd/rgbd_frame.h"
#include "src/rgbd/rgbd_options.h"

namespace bench {

struct MotionResult {
  bool ok = false;
  Pose T_cur_ref = Pose::Identity();  // maps reference-camera points into the current camera
  int matches = 0, inliers = 0;
  bool depth_aligned = false;                       // the PnP pose was refined with both frames' depth (else it stands: align off, or refused)
  std::vector<std::pair<int, int>> inlier_matches;  // (keypoint in ref, keypoint in cur) of each inlier
  std::string failure;
};

MotionResult estimateMotion(const RgbdFrame& ref, const FeatureIndex& ref_index, const RgbdFrame& cur, const FeatureIndex& cur_index,
                            const Intrinsics& K, const MotionOptions& o, unsigned seed);

}  // namespace bench
