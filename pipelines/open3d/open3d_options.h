#pragma once
// The open3d pipeline's options, requirements and Open3D's version (asked of bench-open3d):
// light, for config checks and planning (the pipeline itself: open3d_pipeline.h).
#include <string>

#include "pipelines/pipeline_config.h"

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

std::string unmetRequirementOf(const Open3dOptions& opts, const Dataset& data);
nlohmann::json toolVersionsOf(const Open3dOptions& opts);
// The bench-open3d executable: `binary`, or the one beside the running bench.
std::string open3dToolPath(const Open3dOptions& o);

}  // namespace bench
