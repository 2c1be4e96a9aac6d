#pragma once
// The model-aided tracker (the model-aided tracking paper): ViSP edge tracking on the dataset's 3D
// model, aided by the RGB-D odometry when the model is lost, correcting the odometry when it is
// seen again; modes model-only, vo-only and model+vo for side-by-side comparison. Writes the
// trajectory (in the model's frame), the fused map and tracking.txt (every frame's status).
#include "pipelines/pipeline.h"
#include "pipelines/rgbd/rgbd_pipeline.h"
#include "src/tracker/model_aided.h"
#include "src/tracker/model_tracker.h"

namespace bench {

struct TrackerOptions {
  TrackMode mode = TrackMode::ModelVo;
  std::string model;  // CAO/WRL; empty: the dataset's model
  ModelTrackerOptions tracker;
  LossThresholds loss;
  RgbdOptions vo;                        // odometry and map fusion, the rgbd pipeline's options
  std::string init = "groundtruth";      // groundtruth | pose | pose_file | points
  std::string init_pose;                 // "tx ty tz qx qy qz qw", camera-to-world
  std::string init_pose_file;            // ViSP MODEL.0.pos (cMo)
  std::string init_points, init_pixels;  // ViSP MODEL.init and the pixel positions in the first image
  int map_every = 5;                     // model-only: every n-th frame with depth goes into the map
  std::string mode_name = "model+vo";    // mode, as the config names it
  std::string features = "edge";         // tracker.edges/klt/depth, as the config names them
  static const OptionTable<TrackerOptions>& table();
  static TrackerOptions parse(Params& p);
};

void runPipeline(const TrackerOptions& opts, const Dataset& data, const RunContext& ctx, PipelineOutput& out);
std::string unmetRequirementOf(const TrackerOptions& opts, const Dataset& data);
nlohmann::json toolVersionsOf(const TrackerOptions& opts);

}  // namespace bench
