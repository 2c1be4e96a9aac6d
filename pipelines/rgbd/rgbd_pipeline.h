#pragma once
// The colour-depth pipeline of the comparison paper / the RGB-D SLAM of the model-aided tracking
// paper: SURF features with depth, frame-to-frame motion, small loop closures, pose graph, fused
// coloured point cloud.
#include "pipelines/pipeline.h"
#include "pipelines/rgbd/map_fusion.h"
#include "src/rgbd/depth_offset_estimate.h"
#include "src/rgbd/depth_registration.h"
#include "src/rgbd/rgbd_odometry.h"

namespace bench {

struct RgbdOptions {
  RgbdOdometryOptions odometry;
  FusionOptions fusion;
  std::string matcher = "brute";       // brute | flann: odometry.motion.match.brute_force (a few hundred features a frame: exact search is faster)
  double map_max_depth = 0;            // fusion.max_depth (0: min(max_depth, 6 m))
  DepthRegistration registration;      // applied to every depth map as it is loaded (identity: depth registered to colour)
  bool estimate_depth_offset = false;  // registration's offset (right, down) estimated from a first pass (depth_offset_estimate.h)
  DepthOffsetSearch depth_offset_search;
  static const OptionTable<RgbdOptions>& table();
  static RgbdOptions parse(Params& p);
};

void runPipeline(const RgbdOptions& opts, const Dataset& data, const RunContext& ctx, PipelineOutput& out);
std::string unmetRequirementOf(const RgbdOptions& opts, const Dataset& data);

}  // namespace bench
