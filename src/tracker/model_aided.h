#pragma once
// The model-aided tracker of the model-aided tracking paper: a model tracker (edges on a 3D
// model) gives absolute poses while it sees the model; RGB-D odometry, chained from the last good
// model pose, carries the pose while it does not and is the model tracker's prediction; when the
// model tracker converges again its pose corrects the odometry (reset there: loop closing on the
// model). Modes: model-only, vo-only, model+vo. Numerics only; the model tracker and odometry
// come in from outside.
#include <string>
#include <vector>

#include "src/rgbd/rgbd_odometry.h"
#include "src/tracker/model_tracker.h"
#include "src/util/option_table.h"
#include "src/tracker/tracker_options.h"

namespace bench {

enum class TrackStatus { Model, Aided, Lost };  // "model-tracked", "aided", "lost"
std::string toString(TrackStatus s);

struct TrackedFrame {
  double stamp = 0;
  TrackStatus status = TrackStatus::Lost;
  Pose world_from_cam = Pose::Identity();  // the model frame is the world; meaningful unless Lost
  double projection_error_deg = -1;        // of the model tracker, when it ran
  int features = 0;
  double residual = 0;
  bool corrected = false;  // the model took over again after aided frames: odometry reset here
  std::string why;         // why the model was not trusted
};

struct TrackStats {
  int frames = 0, model = 0, aided = 0, lost = 0;
  int losses = 0;       // times the model was lost (model-tracked -> aided or lost)
  int corrections = 0;  // times the model took over again and corrected the odometry
  int resets = 0;       // odometry resets (every model-tracked frame in model+vo)
  double model_s = 0, vo_s = 0;
};

class ModelAidedTracker {
 public:
  // `model` is null in vo-only mode, `vo` null in model-only mode.
  ModelAidedTracker(TrackMode mode, FrameModelTracker* model, RgbdOdometry* vo, LossThresholds t);
  // The first frame, at a known pose (the initialisation).
  const TrackedFrame& start(double stamp, const cv::Mat& gray, const cv::Mat& depth, const Pose& world_from_cam);
  const TrackedFrame& step(double stamp, const cv::Mat& gray, const cv::Mat& depth);
  // Ends the sequence: the odometry's pose graph is optimised with the model poses as fixed
  // anchors, and the aided frames take their corrected poses.
  void finish();
  const std::vector<TrackedFrame>& frames() const { return frames_; }
  const TrackStats& stats() const { return stats_; }

 private:
  bool trusted(const ModelTrackResult& r, const Pose* prediction, std::string& why) const;
  TrackMode mode_;
  FrameModelTracker* model_;
  RgbdOdometry* vo_;
  LossThresholds t_;
  std::vector<TrackedFrame> frames_;
  std::vector<int> vo_index_;  // odometry frame of each frame
  Pose last_good_ = Pose::Identity();
  bool vo_anchored_ = false;  // the odometry has been put into the model's frame
  TrackStats stats_;
};

}  // namespace bench
