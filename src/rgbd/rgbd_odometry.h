#pragma once
// RGB-D odometry with small loop closures: frame-to-frame motion (3D-2D PnP RANSAC on SURF
// features lifted with depth), keyframes by motion, each new keyframe matched against the
// previous K keyframes (and optionally a few random earlier ones), every accepted match an edge
// of a pose graph optimised with Ceres, incrementally and at the end. An external pose can
// re-anchor the odometry (the model-aided tracker uses it). Numerics only.
#include <memory>
#include <string>
#include <vector>

#include "src/rgbd/depth_offset_estimate.h"
#include "src/rgbd/keyframe_ba.h"
#include "src/rgbd/motion.h"
#include "src/rgbd/pose_graph.h"
#include "src/rgbd/rgbd_frame.h"
#include "src/rgbd/rgbd_options.h"

namespace bench {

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
  // The motions the trajectory uses (frame to frame, relocalisations, loop edges) and how many of
  // them the depth alignment refined (the others are the keypoints' PnP poses).
  int motions = 0, depth_aligned = 0;
  double features_s = 0, motion_s = 0, loops_s = 0, optimisation_s = 0, ba_s = 0;
  KeyframeBaReport ba;
};

// A frame's features lifted with its depth and indexed for matching: all the odometry needs of
// an image. It depends on nothing the odometry has seen, so a caller may prepare the next frame
// on another thread while the current one is tracked.
struct PreparedFrame {
  RgbdFrame data;
  std::unique_ptr<FeatureIndex> index;
  double seconds = 0;  // the time it took
};

class RgbdOdometry {
 public:
  RgbdOdometry(const Intrinsics& K, RgbdOdometryOptions o, unsigned seed);
  ~RgbdOdometry();
  // `depth` in metres (CV_32F). Safe to call from any thread, beside track().
  std::shared_ptr<PreparedFrame> prepare(const cv::Mat& gray, const cv::Mat& depth) const;
  // Tracks the next frame. Returns its record. Afterwards the frame keeps only what it needs as
  // a reference (its depth surface's samples, not its grids: DepthSurface::keepSamplesOnly).
  const FrameRecord& track(double stamp, std::shared_ptr<PreparedFrame> frame);
  const FrameRecord& track(double stamp, const cv::Mat& gray, const cv::Mat& depth) { return track(stamp, prepare(gray, depth)); }
  // External re-anchoring: the last tracked frame is at `world_from_cam`; the map continues in
  // that frame and the next optimisation keeps this pose fixed.
  void resetPose(const Pose& world_from_cam);
  // Optimises the whole pose graph and updates every tracked frame's pose.
  void optimise();
  // After the last frame: the pose graph, then (keyframe_ba) the keyframes' bundle adjustment
  // with depth residuals, and the other frames' poses by the pose graph on the adjusted
  // keyframes.
  void finish();
  // After finish(): the depth camera's offset estimated from the keyframes (depth_offset_estimate.h),
  // from their poses now. `raw_depth`: each keyframe's depth as loaded, in keyframe order (the
  // frames whose record says keyframe); `start`: the registration their lifted points were made with.
  DepthOffsetEstimate estimateDepthOffset(const std::vector<cv::Mat>& raw_depth, const DepthRegistration& start, const DepthOffsetSearch& s) const;
  const std::vector<FrameRecord>& frames() const { return frames_; }
  const OdometryStats& stats() const { return stats_; }
  // Index of the last frame with a pose, or -1.
  int lastTracked() const { return last_; }

 private:
  // A frame's features with their index, shared by the odometry's reference and the keyframes.
  using Indexed = PreparedFrame;
  struct Keyframe {
    std::size_t frame;
    std::shared_ptr<const Indexed> f;
  };
  struct KeyframeProblem {  // the keyframes as adjustKeyframes takes them, with their poses now
    std::vector<Pose> poses;
    std::vector<const RgbdFrame*> frames;
    std::vector<char> fixed;
    KeyframeBaOptions options;
  };
  KeyframeProblem keyframeProblem() const;
  const FrameRecord& trackFrame(double stamp, const std::shared_ptr<const PreparedFrame>& frame);
  bool relocalise(std::size_t idx, const Indexed& cur, FrameRecord& rec);
  void addKeyframe(std::size_t idx, std::shared_ptr<const Indexed> f);
  void countMotion(const MotionResult& m) {  // a motion the trajectory uses
    ++stats_.motions;
    if (m.depth_aligned) ++stats_.depth_aligned;
  }

  Intrinsics K_;
  RgbdOdometryOptions o_;
  unsigned seed_;
  std::vector<FrameRecord> frames_;
  std::vector<PoseEdge> edges_;
  std::vector<int> anchors_;
  std::vector<Keyframe> keyframes_;
  std::vector<VerifiedPair> links_;  // matches between keyframes, for the bundle adjustment
  // The inlier matches that connected the current frame to a keyframe (keyframe index, matches),
  // kept as a link if the frame becomes a keyframe.
  std::pair<int, std::vector<std::pair<int, int>>> pending_{-1, {}};
  std::shared_ptr<const Indexed> prev_;
  int last_ = -1;
  int since_opt_ = 0;
  OdometryStats stats_;
};

}  // namespace bench
