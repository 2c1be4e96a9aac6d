#pragma once
// Keyframe bundle adjustment for RGB-D: the keyframes' matched features are joined into
// landmarks (a match component that holds two features of one keyframe is dropped), and poses
// and landmarks are adjusted with a reprojection residual in every keyframe that sees a landmark
// plus, where the feature has a depth reading, a depth residual weighted by the sensor's noise
// model: sigma(z) = depth_sigma * z^2, as for structured-light and time-of-flight sensors. So
// depth is a measurement with an error, not the truth; the error (and the keypoints') is measured
// from the first adjustment's residuals (estimate_noise). Numerics only.
#include <utility>
#include <vector>

#include "src/core/camera.h"
#include "src/core/geometry.h"
#include "src/rgbd/rgbd_frame.h"
#include "src/sfm/tracks.h"
#include "src/rgbd/rgbd_options.h"

namespace bench {

struct KeyframeBaReport {
  int landmarks = 0, observations = 0, depth_observations = 0, ambiguous = 0;
  int rejected = 0, rejected_depth = 0;           // observations, depth readings left out
  bool adjusted = false;                          // false: nothing to adjust (the figures below mean nothing)
  double initial_rmse_px = 0, final_rmse_px = 0;  // reprojection, px, over the first and the second pass's observations
  double pixel_sigma = 0, depth_sigma = 0;        // the second pass's noise model: as given, or estimated (estimate_noise)
};

// `links`: the inlier matches between keyframes (indices into `frames`), as the SfM's verified
// pairs. Adjusts `world_from_cam` (one per keyframe, of `frames`) in place; keyframes with `fixed` set
// stay (at least one must: depth fixes the scale, a fixed keyframe the rest of the gauge).
// Landmarks start from the depth of their first observation that has one; landmarks without
// any depth reading are left out. Two adjustments: the second without what the first shows to be
// wrong (see the options).
KeyframeBaReport adjustKeyframes(std::vector<Pose>& world_from_cam, const std::vector<const RgbdFrame*>& frames,
                                 const std::vector<VerifiedPair>& links, const std::vector<char>& fixed, const Intrinsics& K,
                                 const KeyframeBaOptions& o);

}  // namespace bench
