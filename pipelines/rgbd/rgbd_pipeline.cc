#include "pipelines/rgbd/rgbd_pipeline.h"

#include <future>
#include <opencv2/imgproc.hpp>

#include "src/util/error.h"

namespace bench {

RgbdOptions RgbdOptions::parse(Params& p) {
  RgbdOptions o;
  RgbdOdometryOptions& d = o.odometry;
  d.surf.hessian_threshold = p.number("hessian_threshold", d.surf.hessian_threshold);
  d.surf.max_keypoints = static_cast<int>(p.integer("max_keypoints", d.surf.max_keypoints));
  d.surf.octaves = static_cast<int>(p.integer("octaves", d.surf.octaves));
  d.surf.init_step = static_cast<int>(p.integer("init_step", d.surf.init_step));
  d.surf.upright = p.boolean("upright", d.surf.upright);
  d.motion.match.ratio = p.number("ratio", d.motion.match.ratio);
  d.motion.match.brute_force = p.choice("matcher", d.motion.match.brute_force ? "brute" : "flann", {"brute", "flann"}) == "brute";
  d.motion.pnp_px = p.number("pnp_px", d.motion.pnp_px);
  d.motion.min_inliers = static_cast<int>(p.integer("min_inliers", d.motion.min_inliers));
  d.lift.min_depth = p.number("min_depth", d.lift.min_depth);
  d.lift.max_depth = p.number("max_depth", d.lift.max_depth);
  d.lift.bilinear = p.boolean("bilinear_depth", d.lift.bilinear);
  d.loop_k = static_cast<int>(p.integer("loop_k", d.loop_k));
  d.random_loops = static_cast<int>(p.integer("random_loops", d.random_loops));
  d.keyframe_translation = p.number("keyframe_translation", d.keyframe_translation);
  d.keyframe_rotation_deg = p.number("keyframe_rotation_deg", d.keyframe_rotation_deg);
  d.keyframe_max_gap = static_cast<int>(p.integer("keyframe_max_gap", d.keyframe_max_gap));
  d.optimise_every = static_cast<int>(p.integer("optimise_every", d.optimise_every));
  o.fusion.voxel = p.number("voxel", o.fusion.voxel);
  o.fusion.pixel_step = static_cast<int>(p.integer("pixel_step", o.fusion.pixel_step));
  o.fusion.outlier_removal = p.boolean("outlier_removal", o.fusion.outlier_removal);
  o.fusion.min_depth = d.lift.min_depth;
  o.fusion.max_depth = p.number("map_max_depth", std::min(d.lift.max_depth, 6.0));
  try {
    d.validate();
    o.fusion.validate();
  } catch (const std::exception& e) {
    p.failCheck(e.what());
  }
  return o;
}

std::string RgbdPipeline::unmetRequirement(const Dataset& data) const {
  if (!data.hasDepth()) return "dataset '" + data.name + "' has no depth: the rgbd pipeline needs colour and depth frames";
  if (data.perFrameIntrinsics())
    return "dataset '" + data.name + "' has images with intrinsics of their own (different sizes or cameras); this pipeline needs one camera";
  return "";
}

void RgbdPipeline::run(const Dataset& data, const RunContext& ctx, PipelineOutput& out) {
  const PinholeK K{data.K.fx, data.K.fy, data.K.cx, data.K.cy};
  RgbdOdometryOptions oo = o_.odometry;
  oo.surf.threads = ctx.threads;
  oo.graph.threads = ctx.threads;
  RgbdOdometry odo(K, oo, ctx.seed);
  std::vector<KeyframeSamples> samples;
  std::vector<std::size_t> sample_frame;
  double load_s = 0, sample_s = 0;
  const double t_start = monotonicSeconds();
  // Frames are decoded one ahead, on a second thread, while the current one is tracked (only when
  // the run may use more than one thread; with one, each frame is decoded when it is needed).
  struct Loaded {
    cv::Mat color, depth, gray;
    double seconds = 0;
  };
  auto load = [&data](std::size_t i) {
    Loaded l;
    const double t = monotonicSeconds();
    l.color = loadImage(data, i);
    l.depth = loadDepth(data, i);
    cv::cvtColor(l.color, l.gray, cv::COLOR_BGR2GRAY);
    l.seconds = monotonicSeconds() - t;
    return l;
  };
  const auto policy = ctx.threads > 1 ? std::launch::async : std::launch::deferred;
  std::future<Loaded> next = std::async(policy, load, 0);
  std::vector<double> registration;  // seconds since the start, as each frame got its pose
  for (std::size_t i = 0; i < data.frames.size(); ++i) {
    double t0 = monotonicSeconds();
    Loaded cur = next.get();
    if (i + 1 < data.frames.size()) next = std::async(policy, load, i + 1);
    load_s += monotonicSeconds() - t0;  // time spent waiting for the frame
    const cv::Mat& color = cur.color;
    const cv::Mat& depth = cur.depth;
    const cv::Mat& gray = cur.gray;
    const FrameRecord& r = odo.track(data.frames[i].stamp, gray, depth.empty() ? cv::Mat(gray.size(), CV_32F, cv::Scalar(0)) : depth);
    if (r.keyframe) {
      t0 = monotonicSeconds();
      samples.push_back(sampleKeyframe(color, depth, K, o_.fusion));
      sample_frame.push_back(i);
      sample_s += monotonicSeconds() - t0;
    }
    if (r.status != FrameStatus::Lost) registration.push_back(monotonicSeconds() - t_start);
    if (i % 10 == 0) ctx.progress(i + 1, data.frames.size());
  }
  odo.optimise();
  const double tracking_s = monotonicSeconds() - t_start;
  double t0 = monotonicSeconds();
  std::vector<Pose> kf_poses;
  for (std::size_t f : sample_frame) kf_poses.push_back(odo.frames()[f].pose);
  out.cloud = fuseMap(samples, kf_poses, o_.fusion);
  const double fusion_s = monotonicSeconds() - t0 + sample_s;
  for (std::size_t i = 0; i < data.frames.size(); ++i) {
    const FrameRecord& r = odo.frames()[i];
    if (r.status == FrameStatus::Lost)
      out.notes.push_back("frame " + std::to_string(data.frames[i].id) + ": " + r.failure);
    else
      out.trajectory.push(data.frames[i].stamp, r.pose);
  }
  const OdometryStats& s = odo.stats();
  out.addStage("load", load_s);
  out.addStage("features", s.features_s);
  out.addStage("motion", s.motion_s);
  out.addStage("loop_closures", s.loops_s);
  out.addStage("optimisation", s.optimisation_s);
  out.addStage("fusion", fusion_s);
  out.extra = {{"frames", s.frames},
               {"lost", s.lost},
               {"keyframes", s.keyframes},
               {"loop_edges", s.loop_edges},
               {"loop_attempts", s.loop_attempts},
               {"relocalised", s.relocalised},
               {"optimisations", s.optimisations},
               {"tracking_fps", tracking_s > 0 ? static_cast<double>(data.frames.size()) / tracking_s : 0.0},
               {"map_points", out.cloud->size()},
               {"registration_s", registration}};
  ctx.progress(data.frames.size(), data.frames.size());
}

}  // namespace bench
