#pragma once
// Where the depth camera sits, estimated from the data itself: its offset (right, down) from the
// colour camera, found with the keyframes' landmarks by least squares. Each landmark (a track of
// the keyframes' matches) is seen by the colour camera (its reprojection in every keyframe) and by
// the depth camera: the depth image, read where the landmark projects from the depth camera's
// centre (bicubic, so that the reading moves smoothly with the offset), must equal the landmark's
// depth there, within the sensor's noise model. Offset, landmarks and keyframe poses are adjusted
// together (the held keyframes stay); then again without what the first solve shows to be wrong. The offset
// along the axis and the readings' scale are held: the first moves every reading by nearly the
// same amount as a depth shift, the second is the scale of the whole map, which only the depth
// itself fixes. The poses come from a pass that read depth registered as it was then believed to
// be, so the caller repeats: a pass with the estimate, an estimate from that pass (see the rgbd
// pipeline's estimate_depth_offset). Numerics only.
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "src/rgbd/depth_registration.h"
#include "src/rgbd/keyframe_ba.h"
#include "src/rgbd/rgbd_options.h"

namespace bench {

struct DepthOffsetEstimate {
  bool estimated = false;  // false: too few landmarks with depth, or beyond the range (`failure` says)
  std::string failure;
  DepthRegistration registration;  // the start's, with the offset found
  int landmarks = 0, depth_observations = 0;
  double rmse_depth_sigmas_start = 0, rmse_depth_sigmas = 0;  // the depth residuals, in sigmas, at the start and at the estimate
};

// `world_from_cam`, `frames`, `links`, `fixed`: the keyframes' poses, features (their points
// lifted with `start`'s registration: the landmarks start from them), matches and held ones, as
// adjustKeyframes takes them; `raw_depth`: each keyframe's depth as loaded (metres, CV_32F, before
// any registration); `start`: the registration to start from (its scale and shift are kept).
// `ba`: the noise model (pixel_sigma, depth_sigma, huber) and the gates (max_initial_px, max_px,
// max_depth_sigmas, iterations).
DepthOffsetEstimate estimateDepthOffset(const std::vector<Pose>& world_from_cam, const std::vector<const RgbdFrame*>& frames,
                                        const std::vector<cv::Mat>& raw_depth, const std::vector<VerifiedPair>& links, const std::vector<char>& fixed,
                                        const Intrinsics& K, const KeyframeBaOptions& ba, const DepthLiftOptions& lift,
                                        const DepthRegistration& start, const DepthOffsetSearch& s);

}  // namespace bench
