#include "pipelines/tracker/tracker_pipeline.h"

#include <filesystem>
#include <fstream>
#include <limits>
#include <opencv2/imgproc.hpp>
#include <sstream>

#include "datasets/images.h"
#include "pipelines/rgbd/map_fusion.h"
#include "src/io/atomic_file.h"
#include "src/io/mesh_io.h"
#include "src/tracker/initial_pose.h"
#include "src/util/error.h"
#include "src/util/text.h"

namespace bench {
namespace fs = std::filesystem;

namespace {

Pose initialPose(const TrackerOptions& o, const Dataset& data, const Intrinsics& K) {
  if (o.init == "groundtruth") {
    if (!data.frames[0].gt) throw Error("init: groundtruth, but the first frame of '" + data.name + "' has no ground-truth pose");
    return *data.frames[0].gt;
  }
  if (o.init == "pose") {
    std::istringstream ss(o.init_pose);
    double v[7];
    for (double& x : v)
      if (!(ss >> x)) throw Error("init_pose: expected 7 numbers \"tx ty tz qx qy qz qw\", got '" + clip(o.init_pose) + "'");
    const std::string q = quaternionProblem(v[3], v[4], v[5], v[6]);
    if (!q.empty()) throw Error("init_pose: " + q);
    return poseFromQuaternion(Vec3(v[0], v[1], v[2]), v[3], v[4], v[5], v[6]);
  }
  if (o.init == "pose_file") return data.model_to_world * readVispPosePose(resolveDataFile(o.init_pose_file, data));
  const std::string pts = resolveDataFile(o.init_points, data), px = resolveDataFile(o.init_pixels, data);
  std::vector<Vec3> world = readVispInitPoints(pts);
  for (Vec3& p : world) p = data.model_to_world.block<3, 3>(0, 0) * p + data.model_to_world.block<3, 1>(0, 3);
  return solveInitialPose(world, readPixelPoints(px), K, pts + " / " + px).world_from_cam;
}

}  // namespace

void runPipeline(const TrackerOptions& opts, const Dataset& data, const RunContext& ctx, PipelineOutput& out) {
  const bool use_model = opts.mode != TrackMode::VoOnly, use_vo = opts.mode != TrackMode::ModelOnly;
  const Intrinsics K = data.K;
  const std::string model_file = resolveDataFile(opts.model.empty() ? data.model : opts.model, data);
  // Our own reader checks the model first (unknown keywords, short or non-planar faces, bad
  // indices: file:line), so ViSP only ever sees a model that parses.
  if (use_model) readMesh(model_file);
  const Pose init = initialPose(opts, data, K);

  std::unique_ptr<VispModelTracker> model;
  if (use_model) {
    ModelTrackerOptions mo = opts.tracker;
    mo.xml = resolveDataFile(mo.xml, data);
    model = std::make_unique<VispModelTracker>(model_file, data.model_to_world, K, data.K.width, data.K.height, mo);
  }
  std::unique_ptr<RgbdOdometry> vo;
  if (use_vo) {
    RgbdOdometryOptions oo = opts.vo.odometry;
    oo.surf.threads = ctx.threads;
    oo.graph.threads = ctx.threads;
    vo = std::make_unique<RgbdOdometry>(K, oo, ctx.seed);
  }
  ModelAidedTracker tracker(opts.mode, model.get(), vo.get(), opts.loss);

  std::vector<KeyframeSamples> samples;
  std::vector<std::size_t> sample_frame;
  double load_s = 0, fusion_s = 0;
  const double t_start = monotonicSeconds();
  std::vector<double> registration;
  for (std::size_t i = 0; i < data.frames.size(); ++i) {
    double t0 = monotonicSeconds();
    const cv::Mat color = loadImage(data, i);
    cv::Mat gray;
    cv::cvtColor(color, gray, cv::COLOR_BGR2GRAY);
    const cv::Mat depth = data.hasDepth() ? loadDepth(data, i) : cv::Mat();
    load_s += monotonicSeconds() - t0;
    const TrackedFrame& f = i == 0 ? tracker.start(data.frames[i].stamp, gray, depth, init) : tracker.step(data.frames[i].stamp, gray, depth);
    if (f.status != TrackStatus::Lost) registration.push_back(monotonicSeconds() - t_start);
    // The map: the odometry's keyframes (model+vo, vo-only), or every n-th frame (model-only).
    const bool sample = !depth.empty() && f.status != TrackStatus::Lost &&
                        (vo ? (!vo->frames().empty() && vo->frames().back().keyframe) : i % static_cast<std::size_t>(opts.map_every) == 0);
    if (sample) {
      t0 = monotonicSeconds();
      samples.push_back(sampleKeyframe(color, depth, K, opts.vo.fusion));
      sample_frame.push_back(i);
      fusion_s += monotonicSeconds() - t0;
    }
    if (i % 10 == 0) ctx.progress(i + 1, data.frames.size());
  }
  tracker.finish();
  const double tracking_s = monotonicSeconds() - t_start;
  const std::vector<TrackedFrame>& frames = tracker.frames();
  double t0 = monotonicSeconds();
  if (!samples.empty()) {
    std::vector<Pose> poses;
    for (std::size_t f : sample_frame) poses.push_back(frames[f].world_from_cam);
    out.cloud = fuseMap(samples, poses, opts.vo.fusion);
  }
  fusion_s += monotonicSeconds() - t0;

  std::ostringstream status;
  status << "# stamp status projection_error_deg features residual corrected why\n";
  status.precision(17);
  for (std::size_t i = 0; i < frames.size(); ++i) {
    const TrackedFrame& f = frames[i];
    status << f.stamp << " " << toString(f.status) << " " << f.projection_error_deg << " " << f.features << " " << f.residual << " "
           << (f.corrected ? 1 : 0) << " " << (f.why.empty() ? "-" : f.why) << "\n";
    if (f.status == TrackStatus::Lost) {
      if (out.notes.size() < 50) out.notes.push_back("frame " + std::to_string(data.frames[i].id) + " lost: " + f.why);
    } else {
      out.trajectory.push(f.stamp, f.world_from_cam);
    }
  }
  writeFileAtomic((fs::path(ctx.work_dir) / "tracking.txt").string(), status.str());
  const TrackStats& s = tracker.stats();
  out.addStage("load", load_s);
  out.addStage("model_tracking", s.model_s);
  out.addStage("odometry", s.vo_s);
  out.addStage("fusion", fusion_s);
  const double n = static_cast<double>(s.frames);
  out.extra = {{"mode", toString(opts.mode)},
               {"frames", s.frames},
               {"model_tracked", s.model},
               {"aided", s.aided},
               {"lost", s.lost},
               {"tracked_fraction", n > 0 ? s.model / n : 0.0},
               {"losses", s.losses},
               {"corrections", s.corrections},
               {"resets", s.resets},
               {"ms_per_frame", n > 0 ? 1000 * tracking_s / n : 0.0},
               {"model_ms_per_frame", n > 0 ? 1000 * s.model_s / n : 0.0},
               {"vo_ms_per_frame", n > 0 ? 1000 * s.vo_s / n : 0.0},
               {"registration_s", registration}};
}

}  // namespace bench
