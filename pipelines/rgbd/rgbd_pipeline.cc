#include "pipelines/rgbd/rgbd_pipeline.h"

#include <algorithm>
#include <deque>
#include <future>
#include <limits>
#include <opencv2/imgproc.hpp>

#include "src/util/error.h"

namespace bench {

namespace {
// The rows of the odometry's and the fusion's parts, in the order of the pipeline's table.
OptionTable<MotionOptions> motionTable() {
  using M = MotionOptions;
  return OptionTable<M>()
      .number("pnp_px", &M::pnp_px, 0, kInf, true, "PnP RANSAC inlier threshold", "px")
      .integer("min_inliers", &M::min_inliers, 6, kNoMax, "a frame's motion needs at least this many PnP inliers");
}
OptionTable<DepthLiftOptions> liftTable() {
  using L = DepthLiftOptions;
  return OptionTable<L>()
      .number("min_depth", &L::min_depth, 0, kInf, false, "depth below this is not used (below max_depth)", "m")
      .number("max_depth", &L::max_depth, 0, kInf, true, "depth beyond this is not used", "m")
      .boolean("bilinear_depth", &L::bilinear, "interpolate depth at a keypoint from its four pixels when they agree");
}
OptionTable<KeyframeBaOptions> keyframeBaTable() {
  using B = KeyframeBaOptions;
  return OptionTable<B>()
      .number("depth_sigma", &B::depth_sigma, 0, kInf, false, "keyframe_ba: depth noise at 1 m, growing with depth squared (0: no depth residuals)",
              "m")
      .number("pixel_sigma", &B::pixel_sigma, 0, kInf, true, "keyframe_ba: keypoint localisation error", "px")
      .number("ba_huber", &B::huber, 0, kInf, true, "keyframe_ba: Huber scale of the residuals, in sigmas")
      .number("ba_max_initial_px", &B::max_initial_px, 0, kInf, true,
              "keyframe_ba: the first adjustment leaves out observations this far from their landmark's projection (or 3x the median error, if more)",
              "px")
      .number("ba_max_px", &B::max_px, 0, kInf, true, "keyframe_ba: the second adjustment leaves out observations this far after the first", "px")
      .number("ba_max_depth_sigmas", &B::max_depth_sigmas, 0, kInf, true,
              "keyframe_ba: the second adjustment leaves out depth readings this many sigmas from their landmark after the first")
      .integer("ba_iterations", &B::iterations, 1, kNoMax, "keyframe_ba: at most this many solver iterations");
}
OptionTable<RgbdOdometryOptions> odometryTable() {
  using D = RgbdOdometryOptions;
  return OptionTable<D>()
      .part(&D::motion, motionTable())
      .part(&D::lift, liftTable())
      .integer("loop_k", &D::loop_k, 0, kNoMax, "previous keyframes each new keyframe is matched with")
      .integer("random_loops", &D::random_loops, 0, kNoMax, "extra random earlier keyframes each new keyframe is matched with")
      .number("keyframe_translation", &D::keyframe_translation, 0, kInf, false, "a new keyframe after this much translation", "m")
      .number("keyframe_rotation_deg", &D::keyframe_rotation_deg, 0, 360, false, "a new keyframe after this much rotation", "deg")
      .integer("keyframe_max_gap", &D::keyframe_max_gap, 1, kNoMax, "a new keyframe after at most this many frames")
      .integer("optimise_every", &D::optimise_every, 0, kNoMax, "new keyframes between pose-graph optimisations (0: only at the end)")
      .boolean("keyframe_ba", &D::keyframe_ba, "after the last frame: bundle adjustment of the keyframes, reprojection plus depth residuals")
      .part(&D::ba, keyframeBaTable());
}
OptionTable<FusionOptions> fusionTable() {
  using F = FusionOptions;
  return OptionTable<F>()
      .number("voxel", &F::voxel, 0, kInf, true, "voxel size of the fused cloud", "m")
      .integer("pixel_step", &F::pixel_step, 1, kNoMax, "fusion: every n-th pixel of a keyframe's depth", "px")
      .boolean("outlier_removal", &F::outlier_removal, "fusion: statistical outlier removal of the fused cloud");
}
}  // namespace

const OptionTable<RgbdOptions>& RgbdOptions::table() {
  using O = RgbdOptions;
  static const OptionTable<O> t =
      OptionTable<O>()
          .include(SurfOptions::table(), std::function<SurfOptions&(O&)>([](O& o) -> SurfOptions& { return o.odometry.surf; }),
                   {"hessian_threshold", "max_keypoints", "octaves", "init_step", "upright"})
          .include(MatchOptions::table(), std::function<MatchOptions&(O&)>([](O& o) -> MatchOptions& { return o.odometry.motion.match; }), {"ratio"})
          .choice("matcher", &O::matcher, {"brute", "flann"}, "exact nearest neighbours (brute) or FLANN's kd-trees")
          .part(&O::odometry, odometryTable())
          .part(&O::fusion, fusionTable())
          .number("map_max_depth", &O::map_max_depth, 0, kInf, false, "fusion: depth beyond this is not fused (0: max_depth, at most 6 m)", "m");
  return t;
}

RgbdOptions RgbdOptions::parse(Params& p) {
  RgbdOptions o;
  table().read(p, o);
  RgbdOdometryOptions& d = o.odometry;
  d.motion.match.brute_force = o.matcher == "brute";
  o.fusion.min_depth = d.lift.min_depth;
  o.fusion.max_depth = o.map_max_depth > 0 ? o.map_max_depth : std::min(d.lift.max_depth, 6.0);
  try {
    d.validate();
    o.fusion.validate();
  } catch (const std::exception& e) {
    p.failCheck(e.what());
  }
  return o;
}

std::string unmetRequirementOf(const RgbdOptions& opts, const Dataset& data) {
  if (!data.hasDepth()) return "dataset '" + data.name + "' has no depth: the rgbd pipeline needs colour and depth frames";
  if (data.perFrameIntrinsics())
    return "dataset '" + data.name + "' has images with intrinsics of their own (different sizes or cameras); this pipeline needs one camera";
  return "";
}

void runPipeline(const RgbdOptions& opts, const Dataset& data, const RunContext& ctx, PipelineOutput& out) {
  const Intrinsics K = data.K;
  RgbdOdometryOptions oo = opts.odometry;
  oo.surf.threads = 1;
  oo.graph.threads = ctx.threads;
  RgbdOdometry odo(K, oo, ctx.seed);
  std::vector<KeyframeSamples> samples;
  std::vector<std::size_t> sample_frame;
  double load_s = 0, sample_s = 0;
  const double t_start = monotonicSeconds();
  // Frames are decoded, and their features found, ahead of tracking on other threads: as many
  // frames at once as the run has threads (each frame on one thread: SURF's own threads would
  // only compete with them); with one thread, each frame is prepared when it is needed. So the
  // features stage runs beside the others: the stages add up to more than the wall time.
  struct Loaded {
    cv::Mat color, depth;
    std::shared_ptr<const PreparedFrame> frame;
  };
  auto load = [&data, &odo](std::size_t i) {
    Loaded l;
    l.color = loadImage(data, i);
    l.depth = loadDepth(data, i);
    cv::Mat gray;
    cv::cvtColor(l.color, gray, cv::COLOR_BGR2GRAY);
    l.frame = odo.prepare(gray, l.depth.empty() ? cv::Mat(gray.size(), CV_32F, cv::Scalar(0)) : l.depth);
    return l;
  };
  const auto policy = ctx.threads > 1 ? std::launch::async : std::launch::deferred;
  const std::size_t ahead = policy == std::launch::async ? static_cast<std::size_t>(ctx.threads) : 0;  // frames beyond the current one
  std::deque<std::future<Loaded>> next;
  std::size_t requested = 0;
  std::vector<double> registration;  // seconds since the start, as each frame got its pose
  for (std::size_t i = 0; i < data.frames.size(); ++i) {
    double t0 = monotonicSeconds();
    for (; requested < data.frames.size() && requested <= i + ahead; ++requested) next.push_back(std::async(policy, load, requested));
    Loaded cur = next.front().get();
    next.pop_front();
    // The time spent waiting for the frame (decoding, and features not hidden behind tracking),
    // less the features' own time when they ran here.
    load_s += std::max(0.0, monotonicSeconds() - t0 - (policy == std::launch::deferred ? cur.frame->seconds : 0.0));
    const cv::Mat& color = cur.color;
    const cv::Mat& depth = cur.depth;
    const FrameRecord& r = odo.track(data.frames[i].stamp, cur.frame);
    if (r.keyframe) {
      t0 = monotonicSeconds();
      samples.push_back(sampleKeyframe(color, depth, K, opts.fusion));
      sample_frame.push_back(i);
      sample_s += monotonicSeconds() - t0;
    }
    if (r.status != FrameStatus::Lost) registration.push_back(monotonicSeconds() - t_start);
    if (i % 10 == 0) ctx.progress(i + 1, data.frames.size());
  }
  odo.finish();
  const double tracking_s = monotonicSeconds() - t_start;
  double t0 = monotonicSeconds();
  std::vector<Pose> kf_poses;
  for (std::size_t f : sample_frame) kf_poses.push_back(odo.frames()[f].world_from_cam);
  out.cloud = fuseMap(samples, kf_poses, opts.fusion);
  const double fusion_s = monotonicSeconds() - t0 + sample_s;
  for (std::size_t i = 0; i < data.frames.size(); ++i) {
    const FrameRecord& r = odo.frames()[i];
    if (r.status == FrameStatus::Lost)
      out.notes.push_back("frame " + std::to_string(data.frames[i].id) + ": " + r.failure);
    else
      out.trajectory.push(data.frames[i].stamp, r.world_from_cam);
  }
  const OdometryStats& s = odo.stats();
  out.addStage("load", load_s);
  out.addStage("features", s.features_s);
  out.addStage("motion", s.motion_s);
  out.addStage("loop_closures", s.loops_s);
  out.addStage("optimisation", s.optimisation_s);
  out.addStage("bundle_adjustment", s.ba_s);
  out.addStage("fusion", fusion_s);
  out.extra = {{"frames", s.frames},
               {"lost", s.lost},
               {"keyframes", s.keyframes},
               {"loop_edges", s.loop_edges},
               {"loop_attempts", s.loop_attempts},
               {"relocalised", s.relocalised},
               {"optimisations", s.optimisations},
               {"ba_landmarks", s.ba.landmarks},
               {"ba_observations", s.ba.observations},
               {"ba_depth_observations", s.ba.depth_observations},
               {"ba_ambiguous", s.ba.ambiguous},
               {"tracking_fps", tracking_s > 0 ? static_cast<double>(data.frames.size()) / tracking_s : 0.0},
               {"map_points", out.cloud->size()},
               {"registration_s", registration}};
  if (s.ba.adjusted) out.extra["ba_rmse_px"] = {s.ba.initial_rmse_px, s.ba.final_rmse_px};  // only a figure that was computed
  ctx.progress(data.frames.size(), data.frames.size());
}

}  // namespace bench
