#pragma once
// RGB-D odometry with small loop closures: frame-to-frame motion (3D-2D PnP RANSAC on SURF
// features lifted with depth), keyframes by motion, each new keyframe matched against the
// previous K keyframes (and optionally a few random earlier ones), every accepted match an edge
// of a pose graph optimised with Ceres, incrementally and at the end. An external pose can
// re-anchor the odometry (the model-aided tracker uses it). Numerics only.
#include <memory>
#include <string>
#include <vector>

#include "src/rgbd/motion.h"
#include "src/rgbd/pose_graph.h"
#include "src/rgbd/rgbd_frame.h"

namespace bench {

struct RgbdOdometryOptions {
  SurfOptions surf;
  DepthLiftOptions lift;
  MotionOptions motion;
  int loop_k = 10;                     // previous keyframes each new keyframe is matched against
  int random_loops = 3;                // extra random earlier keyframes per new keyframe
  double keyframe_translation = 0.08;  // metres since the last keyframe
  double keyframe_rotation_deg = 8;    // degrees since the last keyframe
  int keyframe_max_gap = 10;           // frames
  int optimise_every = 10;             // new keyframes between incremental optimisations (0: only at the end)
  PoseGraphOptions graph;
  RgbdOdometryOptions();
  void validate() const;
};

enum class FrameStatus { Tracked, Lost, Anchored };

struct FrameRecord {
  double stamp = 0;
  FrameStatus status = FrameStatus::Lost;
  Pose world_from_cam = Pose::Identity();  // meaningful unless Lost
  int inliers = 0;
  bool keyframe = false;
  std::string failure;
};

struct OdometryStats {
  int frames = 0, lost = 0, keyframes = 0, loop_edges = 0, loop_attempts = 0, relocalised = 0, resets = 0, optimisations = 0;
  double features_s = 0, motion_s = 0, loops_s = 0, optimisation_s = 0;
};

class RgbdOdometry {
 public:
  RgbdOdometry(const Intrinsics& K, RgbdOdometryOptions o, unsigned seed);
  ~RgbdOdometry();
  // Tracks the next frame; `depth` in metres (CV_32F). Returns its record.
  const FrameRecord& track(double stamp, const cv::Mat& gray, const cv::Mat& depth);
  // External re-anchoring: the last tracked frame is at `world_from_cam`; the map continues in
  // that frame and the next optimisation keeps this pose fixed.
  void resetPose(const Pose& world_from_cam);
  // Optimises the whole pose graph and updates every tracked frame's pose.
  void optimise();
  const std::vector<FrameRecord>& frames() const { return frames_; }
  const OdometryStats& stats() const { return stats_; }
  // Index of the last frame with a pose, or -1.
  int lastTracked() const { return last_; }

 private:
  // A frame's features with their kd-tree, shared by the odometry's reference and the keyframes.
  struct Indexed {
    RgbdFrame data;
    std::unique_ptr<FeatureIndex> index;
  };
  struct Keyframe {
    std::size_t frame;
    std::shared_ptr<const Indexed> f;
  };
  bool relocalise(std::size_t idx, const Indexed& cur, FrameRecord& rec);
  void addKeyframe(std::size_t idx, std::shared_ptr<const Indexed> f);

  Intrinsics K_;
  RgbdOdometryOptions o_;
  unsigned seed_;
  std::vector<FrameRecord> frames_;
  std::vector<PoseEdge> edges_;
  std::vector<int> anchors_;
  std::vector<Keyframe> keyframes_;
  std::shared_ptr<const Indexed> prev_;
  int last_ = -1;
  int since_opt_ = 0;
  OdometryStats stats_;
};

}  // namespace bench
