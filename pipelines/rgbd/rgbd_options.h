#pragma once
// The rgbd pipeline's options (the odometry's, the map's, the depth registration's) and
// requirements: light, for config checks and planning (the pipeline itself: rgbd_pipeline.h).
#include <string>

#include "pipelines/pipeline_config.h"
#include "src/rgbd/rgbd_options.h"

namespace bench {

struct FusionOptions {
  double voxel = 0.02;  // leaf size, metres
  int pixel_step = 4;   // back-project every n-th pixel of a keyframe
  bool outlier_removal = false;
  int sor_neighbours = 20;
  double sor_stddev = 2.0;
  double min_depth = 0.2, max_depth = 6.0;
  static const OptionTable<FusionOptions>& table();  // its rows of the rgbd pipeline's table
  void validate() const;                             // the table's check, then what the pipeline sets (sor_neighbours, the depth range)
};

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

std::string unmetRequirementOf(const RgbdOptions& opts, const Dataset& data);

}  // namespace bench
