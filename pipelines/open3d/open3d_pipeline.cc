#include "pipelines/open3d/open3d_pipeline.h"

#include <unistd.h>

#include <filesystem>
#include <limits>
#include <opencv2/imgcodecs.hpp>

#include "src/io/json_file.h"
#include "src/io/ply.h"
#include "src/io/trajectory_io.h"
#include "src/util/error.h"
#include "src/util/subprocess.h"
#include "src/util/text.h"

namespace bench {
namespace fs = std::filesystem;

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

namespace {
std::string toolPath(const Open3dOptions& o) {
  if (!o.binary.empty()) return o.binary;
  char self[4096];
  const ssize_t n = ::readlink("/proc/self/exe", self, sizeof self - 1);
  if (n <= 0) return "bench-open3d";
  self[n] = 0;
  return (fs::path(self).parent_path() / "bench-open3d").string();
}
}  // namespace

nlohmann::json toolVersionsOf(const Open3dOptions& o) {
  const std::string tool = toolPath(o);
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

void runPipeline(const Open3dOptions& o, const Dataset& data, const RunContext& ctx, PipelineOutput& out) {
  const std::string tool = toolPath(o);
  if (!programAvailable(tool))
    throw Error("bench-open3d not found at " + tool + " (built with the project when Debian's libopen3d-dev is installed)");
  const fs::path work = fs::path(ctx.work_dir) / "work" / "open3d";
  fs::create_directories(work);
  // Open3D reads the files itself: the dataset's own when they are what K describes and the
  // depth is 16-bit PNG, else converted copies (colour as loaded, depth at 5000 units a metre).
  const bool convert_color = data.filesNeedConversion();
  const bool convert_depth = data.depthNeedsConversion() || data.depth_format != DepthFormat::Png16;
  if (convert_color) fs::create_directories(work / "color");
  if (convert_depth) fs::create_directories(work / "depth");
  double t0 = monotonicSeconds();
  nlohmann::json frames = nlohmann::json::array();
  int width = data.K.width, height = data.K.height;
  for (std::size_t i = 0; i < data.frames.size(); ++i) {
    const Frame& f = data.frames[i];
    std::string color = f.image, depth = f.depth;
    char name[32];
    std::snprintf(name, sizeof name, "%06zu.png", i);
    if (convert_color || width <= 0 || height <= 0) {
      const cv::Mat c = loadImage(data, i);
      width = c.cols;
      height = c.rows;
      if (convert_color) {
        color = (work / "color" / name).string();
        if (!cv::imwrite(color, c)) throw Error("cannot write " + color);
      }
    }
    if (convert_depth) {
      const cv::Mat d = loadDepth(data, i);
      cv::Mat units;
      d.convertTo(units, CV_16U, 5000.0);  // saturates beyond 13.1 m
      depth = (work / "depth" / name).string();
      if (!cv::imwrite(depth, units)) throw Error("cannot write " + depth);
    }
    if (depth.empty()) throw Error("frame " + std::to_string(f.id) + " has no depth");
    frames.push_back({{"stamp", f.stamp}, {"color", color}, {"depth", depth}});
  }
  if (convert_color || convert_depth) out.addStage("conversion", monotonicSeconds() - t0);
  const std::string trajectory = (work / "trajectory.txt").string(), cloud = (work / "cloud.ply").string(), report = (work / "report.json").string();
  const nlohmann::json job = {
      {"intrinsic", {{"width", width}, {"height", height}, {"fx", data.K.fx}, {"fy", data.K.fy}, {"cx", data.K.cx}, {"cy", data.K.cy}}},
      {"depth_per_metre", convert_depth ? 5000.0 : 1.0 / data.depth_scale},
      {"frames", frames},
      {"options",
       {{"odometry", o.odometry},
        {"depth_min", o.depth_min},
        {"depth_max", o.depth_max},
        {"depth_diff_max", o.depth_diff_max},
        {"iterations", {20, 10, 5}},
        {"icp_voxel", o.icp_voxel},
        {"icp_distance", o.icp_distance},
        {"fuse", o.fuse},
        {"voxel", o.voxel},
        {"sdf_trunc", o.sdf_trunc},
        {"fuse_every", o.fuse_every}}},
      {"threads", ctx.threads},
      {"trajectory", trajectory},
      {"cloud", cloud},
      {"report", report}};
  const std::string job_file = (work / "job.json").string();
  writeJsonFile(job_file, job, 2);
  const std::string log = (work / "bench-open3d.log").string();
  t0 = monotonicSeconds();
  const int rc = runCommand({tool, job_file}, log);
  if (rc != 0) throw Error("bench-open3d exited with code " + std::to_string(rc) + ": " + clip(tailOfFile(log, 5), 400));
  const nlohmann::json rep = readJsonFile(report);
  out.addStage("odometry", rep.value("odometry_s", 0.0));
  if (o.fuse) out.addStage("fusion", rep.value("fusion_s", 0.0));
  (void)t0;
  const Trajectory all = readTum(trajectory);
  if (all.size() != data.frames.size())
    throw Error("bench-open3d wrote " + std::to_string(all.size()) + " poses for " + std::to_string(data.frames.size()) + " frames");
  // Open3D keeps a frame whose odometry failed at the pose before it (its identity fallback), so
  // the frames after it go on from there; that pose is a guess, not an estimate: the frame is left
  // out of the trajectory (it counts as not registered) and named.
  std::vector<bool> guessed(all.size(), false);
  int failed = 0;
  for (const auto& i : rep.value("failed", nlohmann::json::array())) {
    const std::size_t k = i.get<std::size_t>();
    if (k >= all.size()) throw Error("bench-open3d reported frame " + std::to_string(k) + " of " + std::to_string(all.size()));
    guessed[k] = true;
    if (++failed <= 20) out.notes.push_back("frame " + std::to_string(data.frames[k].id) + ": Open3D's odometry failed (not registered)");
  }
  for (std::size_t k = 0; k < all.size(); ++k)
    if (!guessed[k]) {
      out.trajectory.stamps.push_back(all.stamps[k]);
      out.trajectory.poses.push_back(all.poses[k]);
    }
  out.extra["odometry_failed_frames"] = failed;
  out.extra["odometry"] = o.odometry;
  if (o.fuse) {
    out.extra["cloud_points"] = rep.value("cloud_points", 0);
    if (rep.value("cloud_points", 0) > 0)
      out.cloud = readPlyCloud(cloud);
    else  // no depth within depth_max: no surface, said so (the run has no cloud, its C2M is not computed)
      out.notes.push_back("the TSDF volume holds no surface (no depth within depth_max " + fixed(o.depth_max, 2) + " m?): no cloud");
  }
}

}  // namespace bench
