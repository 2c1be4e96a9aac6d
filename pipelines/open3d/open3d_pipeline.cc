#include "pipelines/open3d/open3d_pipeline.h"

#include <unistd.h>

#include <filesystem>
#include <limits>
#include <opencv2/imgcodecs.hpp>

#include "datasets/images.h"
#include "src/io/json_file.h"
#include "src/io/ply.h"
#include "src/io/trajectory_io.h"
#include "src/util/error.h"
#include "src/util/subprocess.h"
#include "src/util/text.h"

namespace bench {
namespace fs = std::filesystem;

void runPipeline(const Open3dOptions& o, const Dataset& data, const RunContext& ctx, PipelineOutput& out) {
  const std::string tool = open3dToolPath(o);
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
