#pragma once
// The colour-depth pipeline of the comparison paper / the RGB-D SLAM of the model-aided tracking
// paper: SURF features with depth, frame-to-frame motion, small loop closures, pose graph, fused
// coloured point cloud.
#include "pipelines/pipeline.h"
#include "pipelines/rgbd/rgbd_options.h"
#include "pipelines/rgbd/map_fusion.h"
#include "src/rgbd/depth_offset_estimate.h"
#include "src/rgbd/depth_registration.h"
#include "src/rgbd/rgbd_odometry.h"

namespace bench {

void runPipeline(const RgbdOptions& opts, const Dataset& data, const RunContext& ctx, PipelineOutput& out);

}  // namespace bench
