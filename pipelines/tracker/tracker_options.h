#pragma once
// The tracker pipeline's options (the model tracker's, the loss test's, the odometry's: the rgbd
// pipeline's), requirements and ViSP's version: light, for config checks and planning (the
// pipeline itself: tracker_pipeline.h).
#include <string>

#include "pipelines/pipeline_config.h"
#include "pipelines/rgbd/rgbd_options.h"
#include "src/tracker/tracker_options.h"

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

std::string unmetRequirementOf(const TrackerOptions& opts, const Dataset& data);
nlohmann::json toolVersionsOf(const TrackerOptions& opts);
// A file named in the params: as given, else relative to the dataset's folder.
std::string resolveDataFile(const std::string& path, const Dataset& data);

}  // namespace bench
