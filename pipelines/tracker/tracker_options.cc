#include "pipelines/tracker/tracker_options.h"

#include <filesystem>

#include "src/util/option_table.h"

namespace bench {
namespace fs = std::filesystem;

namespace {
OptionTable<TrackerOptions> trackerTable() {
  using O = TrackerOptions;
  return OptionTable<O>()
      .choice("mode", &O::mode_name, {"model-only", "vo-only", "model+vo"},
              "the model tracker alone, the RGB-D odometry alone, or the tracker aided by the odometry")
      .text("model", &O::model, "CAO/WRL model (relative: to the dataset's folder); empty: the dataset's")
      .choice("features", &O::features, {"edge", "edge+klt", "edge+depth", "edge+klt+depth", "klt", "depth"},
              "what ViSP's model-based tracker follows: moving edges, KLT points, dense depth")
      .part(&O::tracker, ModelTrackerOptions::table())
      .part(&O::loss, LossThresholds::table())
      .choice("init", &O::init, {"groundtruth", "pose", "pose_file", "points"},
              "the first pose: the ground truth's, a given pose, ViSP's MODEL.0.pos, or 2D-3D points")
      .text("init_pose", &O::init_pose, "init: pose: \"tx ty tz qx qy qz qw\", camera to world")
      .text("init_pose_file", &O::init_pose_file, "init: pose_file: ViSP MODEL.0.pos (cMo)")
      .text("init_points", &O::init_points, "init: points: ViSP MODEL.init (3D points)")
      .text("init_pixels", &O::init_pixels, "init: points: their pixels in the first image (u v a line)")
      .integer("map_every", &O::map_every, 1, kNoMax, "model-only: every n-th frame with depth goes into the map");
}
}  // namespace

// A file named in the params: as given, else relative to the dataset's folder.
std::string resolveDataFile(const std::string& path, const Dataset& data) {
  if (path.empty() || fs::exists(path) || fs::path(path).is_absolute()) return path;
  const fs::path in_data = fs::path(data.root) / path;
  return fs::exists(in_data) ? in_data.string() : path;
}

const OptionTable<TrackerOptions>& TrackerOptions::table() {
  static const OptionTable<TrackerOptions> t = trackerTable();
  return t;
}

TrackerOptions TrackerOptions::parse(Params& p) {
  TrackerOptions o;
  o.vo = RgbdOptions::parse(p);  // the odometry's own keys (max_keypoints, loop_k, voxel, ...)
  table().read(p, o);
  o.mode = parseTrackMode(o.mode_name);
  ModelTrackerOptions& t = o.tracker;
  t.edges = o.features.find("edge") != std::string::npos;
  t.klt = o.features.find("klt") != std::string::npos;
  t.depth = o.features.find("depth") != std::string::npos;
  try {
    t.validate();
    o.loss.validate();
  } catch (const std::exception& e) {
    p.failCheck(e);
  }
  if (o.init == "pose" && o.init_pose.empty()) p.fail("init_pose", "is required with init: pose (\"tx ty tz qx qy qz qw\")");
  if (o.init == "pose_file" && o.init_pose_file.empty()) p.fail("init_pose_file", "is required with init: pose_file (ViSP MODEL.0.pos)");
  if (o.init == "points" && (o.init_points.empty() || o.init_pixels.empty()))
    p.fail("init_points", "init: points needs init_points (ViSP MODEL.init) and init_pixels (u v per point)");
  return o;
}

nlohmann::json toolVersionsOf(const TrackerOptions& opts) { return {{"visp", vispVersion()}}; }

std::string unmetRequirementOf(const TrackerOptions& opts, const Dataset& data) {
  if (data.frames.empty()) return "dataset '" + data.name + "' has no frames";
  const bool use_model = opts.mode != TrackMode::VoOnly, use_vo = opts.mode != TrackMode::ModelOnly;
  if (use_vo && !data.hasDepth())
    return "the " + toString(opts.mode) + " mode needs depth; dataset '" + data.name + "' has none (use mode: model-only)";
  if (data.perFrameIntrinsics())
    return "dataset '" + data.name + "' has images with intrinsics of their own (different sizes or cameras); this pipeline needs one camera";
  const std::string model_file = resolveDataFile(opts.model.empty() ? data.model : opts.model, data);
  if (use_model && model_file.empty())
    return "dataset '" + data.name + "' has no 3D model for the tracker: set the dataset's `model` or the pipeline's `model`";
  if (use_model && !fs::exists(model_file)) return model_file + ": model file not found";
  return "";
}

}  // namespace bench
