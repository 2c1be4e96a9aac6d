#include "pipelines/open3d/open3d_options.h"

#include <filesystem>
#include <limits>

#include "src/util/subprocess.h"
#include "src/util/text.h"

namespace bench {

const OptionTable<Open3dOptions>& Open3dOptions::table() {
  using O = Open3dOptions;
  constexpr double kInf = std::numeric_limits<double>::infinity();
  static const OptionTable<O> t =
      OptionTable<O>()
          .choice("odometry", &O::odometry, {"hybrid", "color", "icp"},
                  "Open3D's frame-to-frame odometry: hybrid (photometric and geometric terms, Open3D's default), color (photometric "
                  "only) or icp (point-to-plane ICP of the frames' clouds)")
          .number("depth_min", &O::depth_min, 0, kInf, false, "depth below this is not used (Open3D's OdometryOption default)", "m")
          .number("depth_max", &O::depth_max, 0, kInf, true, "depth beyond this is not used, in odometry and fusion (Open3D's default)", "m")
          .number("depth_diff_max", &O::depth_diff_max, 0, kInf, true,
                  "odometry: correspondences whose depths differ by more than this are not used (Open3D's default)", "m")
          .number("icp_voxel", &O::icp_voxel, 0, kInf, true, "icp: voxel size the frames' clouds are downsampled to", "m")
          .number("icp_distance", &O::icp_distance, 0, kInf, true, "icp: the largest correspondence distance", "m")
          .boolean("fuse", &O::fuse, "fuse every frame's depth and colour into a TSDF volume; its surface points are the run's cloud (C2M)")
          .number("voxel", &O::voxel, 0, kInf, true, "fuse: the TSDF voxel size", "m")
          .number("sdf_trunc", &O::sdf_trunc, 0, kInf, true, "fuse: the TSDF truncation distance", "m")
          .integer("fuse_every", &O::fuse_every, 1, 1000, "fuse: integrate every n-th frame")
          .text("binary", &O::binary, "the bench-open3d executable (default: the one beside the running bench)");
  return t;
}

Open3dOptions Open3dOptions::parse(Params& p) {
  Open3dOptions o = table().parsed(p);
  if (o.depth_min >= o.depth_max) p.fail("depth_min", "depth_min must be below depth_max");
  if (o.sdf_trunc < o.voxel) p.fail("sdf_trunc", "sdf_trunc must be at least the voxel size");
  return o;
}

std::string open3dToolPath(const Open3dOptions& o) {
  if (!o.binary.empty()) return o.binary;
  const std::string beside = besideSelf("bench-open3d");
  return beside.empty() ? "bench-open3d" : beside;
}

nlohmann::json toolVersionsOf(const Open3dOptions& o) {
  const std::string tool = open3dToolPath(o);
  if (!programAvailable(tool)) return {{"open3d", ""}};
  return {{"open3d", trim(captureCommand({tool, "--version"}, 256))}};
}

std::string unmetRequirementOf(const Open3dOptions&, const Dataset& data) {
  if (!data.hasDepth()) return "dataset '" + data.name + "' has no depth: the open3d pipeline needs colour and depth frames";
  if (data.perFrameIntrinsics())
    return "dataset '" + data.name + "' has images with intrinsics of their own (different sizes or cameras); this pipeline needs one camera";
  if (data.frames.size() < 2) return "dataset '" + data.name + "' has fewer than two frames";
  return "";
}

}  // namespace bench
