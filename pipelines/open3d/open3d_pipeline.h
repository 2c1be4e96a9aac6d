#pragma once
// Open3D's RGB-D pipeline beside the rgbd baseline (its peer, as COLMAP is the sfm baseline's):
// frame-to-frame RGB-D odometry (Open3D's hybrid photometric and geometric term, the colour term
// alone, or point-to-plane ICP), then a TSDF volume fused from every frame's depth and colour for
// C2M. It runs Open3D 0.16 (Debian's libopen3d-dev) in its own executable, bench-open3d
// (open3d_tool.cc), so that neither bench nor bench-full loads Open3D and its GL libraries.
// Loop closures (Open3D's fragments and pose graph) are not run: the figures are of its odometry.
#include <string>

#include "pipelines/pipeline.h"

namespace bench {

struct Open3dOptions {
  std::string odometry = "hybrid";  // hybrid | color | icp
  double depth_min = 0;             // m: Open3D's OdometryOption defaults
  double depth_max = 4;
  double depth_diff_max = 0.03;
  double icp_voxel = 0.02;     // icp: the clouds' voxel size
  double icp_distance = 0.05;  // icp: the correspondence distance
  bool fuse = true;            // the TSDF cloud
  double voxel = 0.01;         // TSDF voxel size
  double sdf_trunc = 0.04;     // TSDF truncation distance
  int fuse_every = 1;          // integrate every n-th frame
  std::string binary;          // bench-open3d ("" : the one beside the running bench)
  static const OptionTable<Open3dOptions>& table();
  static Open3dOptions parse(Params& p);
};

void runPipeline(const Open3dOptions& opts, const Dataset& data, const RunContext& ctx, PipelineOutput& out);
std::string unmetRequirementOf(const Open3dOptions& opts, const Dataset& data);
nlohmann::json toolVersionsOf(const Open3dOptions& opts);

}  // namespace bench
