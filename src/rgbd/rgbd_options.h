#pragma once
// What a config may set of the RGB-D odometry (src/rgbd: the motion and its depth alignment,
// depth lifting, keyframes and loops, the pose graph, the keyframes' adjustment, depth
// registration and its offset search): the options structs with their tables, light (no OpenCV,
// no Ceres), so that config checks and planning run without the numerics they configure.
#include "src/core/geometry.h"
#include "src/features/feature_options.h"

namespace bench {

template <class T>
class OptionTable;

struct DepthAlignOptions {
  bool enabled = true;
  int step = 2;                                          // reference samples: every step-th pixel of the half-resolution depth
  int iterations = 6;                                    // Gauss-Newton steps at most
  double max_diff = 0.05;                                // m: a sample is associated when the surface is this close to it
  double depth_sigma = 0.003;                            // m at 1 m, growing with z^2: a depth sample's noise
  double pixel_sigma = 1.0;                              // px: a keypoint's
  static const OptionTable<DepthAlignOptions>& table();  // src/rgbd/rgbd_options.cc
  void validate() const;                                 // the table's check
};

struct DepthLiftOptions {
  double min_depth = 0.2, max_depth = 8.0;              // metres; readings outside are invalid
  bool bilinear = false;                                // bilinear over the 4 neighbours when all are valid and close
  static const OptionTable<DepthLiftOptions>& table();  // src/rgbd/rgbd_options.cc
  void validate() const;                                // the table's check, then min_depth < max_depth
};

struct MotionOptions {
  MatchOptions match;
  double pnp_px = 3.0;
  int min_inliers = 20;
  int iterations = 200;
  DepthAlignOptions align;                           // the PnP pose refined with both frames' depth
  static const OptionTable<MotionOptions>& table();  // src/rgbd/rgbd_options.cc
  void validate() const;                             // the table's check (and the matching's, and iterations')
};

struct KeyframeBaOptions {
  double depth_sigma = 0.003;  // m at 1 m of depth, growing with depth squared (0: no depth residuals)
  double pixel_sigma = 1.0;    // px, the keypoints' localisation error
  double huber = 2.0;          // Huber scale of both residuals, in sigmas
  double max_initial_px =
      4;              // the first adjustment leaves out observations this far from their landmark's projection (or 3x the median error, if more)
  double max_px = 4;  // after a first adjustment, observations this far are left out, and the rest adjusted again
  double max_depth_sigmas = 4;  // after a first adjustment, depth readings this many sigmas from the landmark are left out
  // After the first adjustment, pixel_sigma and depth_sigma measured from its residuals (robustly,
  // corrected for the unknowns the residuals absorb) and the second adjustment weighted by them.
  bool estimate_noise = true;
  int iterations = 30;
  int threads = 1;
  static const OptionTable<KeyframeBaOptions>& table();  // src/rgbd/rgbd_options.cc
  void validate() const;                                 // the table's check
};

struct PoseGraphOptions {
  double rotation_weight = 10.0;  // relative weight of rotation residuals (rad) to translation (m)
  double huber = 1.0;             // robust loss scale on the whitened residual
  int max_iterations = 50;
  int threads = 1;
};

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
  bool keyframe_ba = true;  // finish(): bundle adjustment of the keyframes with depth residuals
  KeyframeBaOptions ba;
  RgbdOdometryOptions();
  static const OptionTable<RgbdOdometryOptions>& table();  // src/rgbd/rgbd_options.cc (surf's rows are the pipeline's choice)
  void validate() const;                                   // each part's, and the table's check
};

struct DepthRegistration {
  Vec3 offset = Vec3::Zero();   // the depth camera's centre in the colour camera's frame, metres
  double scale = 1, shift = 0;  // z = scale * raw + shift
  bool identity() const { return offset == Vec3::Zero() && scale == 1 && shift == 0; }
  static const OptionTable<DepthRegistration>& table();  // src/rgbd/rgbd_options.cc
  void validate() const;                                 // the table's check, then the offset within 1 m (OptionError)
};

struct DepthOffsetSearch {
  double range = 0.05;                                   // m: an estimate farther than this from the start (right or down) is refused
  double resolution = 0.001;                             // m: passes stop when the estimate moves less than this
  static const OptionTable<DepthOffsetSearch>& table();  // src/rgbd/rgbd_options.cc
  void validate() const;                                 // the table's check, then resolution <= range (OptionError)
};

}  // namespace bench
