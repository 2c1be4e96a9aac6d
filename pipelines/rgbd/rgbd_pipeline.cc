#include "pipelines/rgbd/rgbd_pipeline.h"

#include <algorithm>
#include <deque>
#include <future>
#include <limits>
#include <memory>
#include <optional>
#include <opencv2/imgproc.hpp>

#include "datasets/images.h"
#include "src/util/error.h"

namespace bench {

namespace {
// One pass over every frame: tracking (frames prepared ahead), the keyframes' map samples, finish().
struct Pass {
  std::unique_ptr<RgbdOdometry> odo;
  std::vector<KeyframeSamples> samples;
  std::vector<std::size_t> sample_frame;
  std::vector<cv::Mat> keyframe_depth;  // raw, as loaded (when asked for)
  std::vector<double> posed_at;         // seconds since the run's start, as each frame got its pose
  double load_s = 0, sample_s = 0, tracking_s = 0;
};

// `reg`: how depth is registered to colour as it is loaded; `keep_depth`: keep the keyframes' raw
// depth; progress reported as frames [first, first + n) of `total`.
Pass trackAll(const RgbdOptions& opts, const DepthRegistration& reg, bool keep_depth, const Dataset& data, const RunContext& ctx, double t_start,
              std::size_t first, std::size_t total) {
  const Intrinsics K = data.K;
  RgbdOdometryOptions oo = opts.odometry;
  oo.surf.threads = 1;
  oo.graph.threads = ctx.threads;
  Pass pass;
  pass.odo = std::make_unique<RgbdOdometry>(K, oo, ctx.seed);
  RgbdOdometry& odo = *pass.odo;
  const double t_begin = monotonicSeconds();
  // Frames are decoded, and their features found, ahead of tracking on other threads: as many
  // frames at once as the run has threads (each frame on one thread: SURF's own threads would
  // only compete with them); with one thread, each frame is prepared when it is needed. So the
  // features stage runs beside the others: the stages add up to more than the wall time.
  struct Loaded {
    cv::Mat color, depth, raw_depth;
    std::shared_ptr<PreparedFrame> frame;
  };
  auto load = [&data, &odo, &reg, keep_depth](std::size_t i) {
    Loaded l;
    l.color = loadImage(data, i);
    l.depth = loadDepth(data, i);
    if (keep_depth) l.raw_depth = l.depth;
    if (!l.depth.empty() && !reg.identity()) l.depth = registerDepth(l.depth, data.K, reg);
    cv::Mat gray;
    cv::cvtColor(l.color, gray, cv::COLOR_BGR2GRAY);
    l.frame = odo.prepare(gray, l.depth.empty() ? cv::Mat(gray.size(), CV_32F, cv::Scalar(0)) : l.depth);
    return l;
  };
  const auto policy = ctx.threads > 1 ? std::launch::async : std::launch::deferred;
  const std::size_t ahead = policy == std::launch::async ? static_cast<std::size_t>(ctx.threads) : 0;  // frames beyond the current one
  std::deque<std::future<Loaded>> next;
  std::size_t requested = 0;
  for (std::size_t i = 0; i < data.frames.size(); ++i) {
    double t0 = monotonicSeconds();
    for (; requested < data.frames.size() && requested <= i + ahead; ++requested) next.push_back(std::async(policy, load, requested));
    Loaded cur = next.front().get();
    next.pop_front();
    // The time spent waiting for the frame (decoding, and features not hidden behind tracking),
    // less the features' own time when they ran here.
    pass.load_s += std::max(0.0, monotonicSeconds() - t0 - (policy == std::launch::deferred ? cur.frame->seconds : 0.0));
    const FrameRecord& r = odo.track(data.frames[i].stamp, cur.frame);
    if (r.keyframe) {
      t0 = monotonicSeconds();
      pass.samples.push_back(sampleKeyframe(cur.color, cur.depth, K, opts.fusion));
      pass.sample_frame.push_back(i);
      pass.sample_s += monotonicSeconds() - t0;
      if (keep_depth) pass.keyframe_depth.push_back(cur.raw_depth.empty() ? cv::Mat(cur.color.size(), CV_32F, cv::Scalar(0)) : cur.raw_depth);
    }
    if (r.status != FrameStatus::Lost) pass.posed_at.push_back(monotonicSeconds() - t_start);
    if (i % 10 == 0) ctx.progress(first + i + 1, total);
  }
  odo.finish();
  pass.tracking_s = monotonicSeconds() - t_begin;
  return pass;
}
}  // namespace

void runPipeline(const RgbdOptions& opts, const Dataset& data, const RunContext& ctx, PipelineOutput& out) {
  const double t_start = monotonicSeconds();
  const std::size_t n = data.frames.size();
  DepthRegistration reg = opts.registration;
  std::optional<DepthOffsetEstimate> estimate;
  double estimate_s = 0;
  int passes = 1;
  bool settled = true;
  Pass pass;
  if (!opts.estimate_depth_offset) {
    pass = trackAll(opts, reg, false, data, ctx, t_start, 0, n);
  } else {
    // A pass with the given registration, the offset estimated from its keyframes, a pass with
    // that, and again from there until it stays put: a pass's keyframes and matches lean on the
    // depth it was run with, so the first estimate falls short of the truth.
    constexpr int kMaxPasses = 4;
    const DepthOffsetSearch& search = opts.depth_offset_search;
    pass = trackAll(opts, reg, true, data, ctx, t_start, 0, kMaxPasses * n);
    for (;;) {
      estimate = pass.odo->estimateDepthOffset(pass.keyframe_depth, reg, search);
      if (!estimate->estimated) break;
      const double moved = (estimate->registration.offset - reg.offset).norm();
      if (moved < search.resolution) break;  // the last pass ran (about) at the estimate
      if (passes == kMaxPasses) {
        settled = false;
        break;
      }
      reg = estimate->registration;
      pass = trackAll(opts, reg, true, data, ctx, t_start, static_cast<std::size_t>(passes) * n, kMaxPasses * n);
      ++passes;
    }
    estimate_s = monotonicSeconds() - t_start - pass.tracking_s;
  }
  const RgbdOdometry& odo = *pass.odo;
  const double tracking_s = pass.tracking_s;
  double t0 = monotonicSeconds();
  std::vector<Pose> kf_poses;
  for (std::size_t f : pass.sample_frame) kf_poses.push_back(odo.frames()[f].world_from_cam);
  out.cloud = fuseMap(pass.samples, kf_poses, opts.fusion);
  const double fusion_s = monotonicSeconds() - t0 + pass.sample_s;
  const double load_s = pass.load_s;
  const std::vector<double>& registration = pass.posed_at;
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
               {"motions", s.motions},
               {"depth_aligned_motions", s.depth_aligned},
               {"optimisations", s.optimisations},
               {"ba_landmarks", s.ba.landmarks},
               {"ba_observations", s.ba.observations},
               {"ba_depth_observations", s.ba.depth_observations},
               {"ba_ambiguous", s.ba.ambiguous},
               {"tracking_fps", tracking_s > 0 ? static_cast<double>(data.frames.size()) / tracking_s : 0.0},
               {"map_points", out.cloud->size()},
               {"registration_s", registration}};
  if (s.ba.adjusted) {  // only figures that were computed
    out.extra["ba_rmse_px"] = {s.ba.initial_rmse_px, s.ba.final_rmse_px};
    out.extra["ba_sigmas"] = {s.ba.pixel_sigma, s.ba.depth_sigma};
  }
  if (!reg.identity() || estimate) {
    out.extra["depth_offset_m"] = {reg.offset.x(), reg.offset.y(), reg.offset.z()};
    out.extra["depth_scale_shift"] = {reg.scale, reg.shift};
  }
  if (estimate) {
    out.addStage("depth_offset_estimate", estimate_s);  // the passes before the last and the estimates
    out.extra["depth_offset_passes"] = passes;
    char b[400];
    if (estimate->estimated) {
      out.extra["depth_offset_estimate_m"] = {estimate->registration.offset.x(), estimate->registration.offset.y(),
                                              estimate->registration.offset.z()};
      out.extra["depth_offset_rmse_sigmas"] = {estimate->rmse_depth_sigmas_start, estimate->rmse_depth_sigmas};
      out.extra["depth_offset_readings"] = estimate->depth_observations;
      std::snprintf(b, sizeof b,
                    "depth offset estimated from the data: the depth camera %.1f mm right of and %.1f mm below the colour camera "
                    "(%d passes; the last pass's %d readings of %d landmarks: rms %.3f sigmas as registered, %.3f at its estimate %.1f, %.1f mm%s)",
                    1000 * reg.offset.x(), 1000 * reg.offset.y(), passes, estimate->depth_observations, estimate->landmarks,
                    estimate->rmse_depth_sigmas_start, estimate->rmse_depth_sigmas, 1000 * estimate->registration.offset.x(),
                    1000 * estimate->registration.offset.y(), settled ? "" : "; it had not settled: the run used the one before");
    } else {
      // The run used the last estimate that could be made, or the given registration.
      std::snprintf(
          b, sizeof b,
          "depth offset: not estimated from pass %d (%s); depth registered with the depth camera %.1f mm right of and %.1f mm below the colour camera (%s)",
          passes, estimate->failure.c_str(), 1000 * reg.offset.x(), 1000 * reg.offset.y(), passes == 1 ? "as given" : "the previous pass's estimate");
    }
    out.notes.push_back(b);
  }
  ctx.progress(data.frames.size(), data.frames.size());
}

}  // namespace bench
