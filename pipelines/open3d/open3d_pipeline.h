#pragma once
// Open3D's RGB-D pipeline beside the rgbd baseline (its peer, as COLMAP is the sfm baseline's):
// frame-to-frame RGB-D odometry (Open3D's hybrid photometric and geometric term, the colour term
// alone, or point-to-plane ICP), then a TSDF volume fused from every frame's depth and colour for
// C2M. It runs Open3D 0.16 (Debian's libopen3d-dev) in its own executable, bench-open3d
// (open3d_tool.cc), so that neither bench nor bench-full loads Open3D and its GL libraries.
// Loop closures (Open3D's fragments and pose graph) are not run: the figures are of its odometry.
#include <string>

#include "pipelines/pipeline.h"
#include "pipelines/open3d/open3d_options.h"

namespace bench {

void runPipeline(const Open3dOptions& opts, const Dataset& data, const RunContext& ctx, PipelineOutput& out);

}  // namespace bench
