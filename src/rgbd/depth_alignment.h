#pragma once
// A frame-to-frame motion refined with both frames' depth: point-to-plane distances of the
// reference frame's depth samples to the current frame's surface (projective association, the
// normal from the current depth's neighbours), weighted by a depth noise growing with z^2,
// together with the reprojection errors of the keypoint matches the motion was found with;
// Gauss-Newton on the six degrees of freedom, Huber-weighted. Where keypoints give a pose to a
// fraction of a pixel, the depth of thousands of pixels pins it further (as KinectFusion's and
// Open3D's geometric terms do). Numerics only.
#include <opencv2/core.hpp>
#include <vector>

#include "src/core/camera.h"
#include "src/core/geometry.h"
#include "src/util/option_table.h"
#include "src/rgbd/rgbd_options.h"

namespace bench {

// A frame's depth as the alignment uses it, made once per frame (in the frame's preparation):
// at half resolution (pixel (u, v) of it is pixel (2u, 2v) of the full map), each valid pixel's
// point and surface normal (from its four neighbours; NaN at depth edges and holes), and the
// samples it contributes as a reference (every o.step-th pixel).
struct DepthSurface {
  int cols = 0, rows = 0;
  std::vector<Eigen::Vector3f> points, normals;  // rows x cols, camera frame; NaN where not valid
  std::vector<Eigen::Vector3f> samples;
  bool empty() const { return cols == 0; }
  // What a frame needs once it is only a reference: its samples (the grids are a current
  // frame's: 1.8 MB at VGA, where the samples are 0.2 MB).
  void keepSamplesOnly() {  // (swapped out: assigning {} would keep the capacity)
    std::vector<Eigen::Vector3f>().swap(points);
    std::vector<Eigen::Vector3f>().swap(normals);
  }
};
DepthSurface makeDepthSurface(const cv::Mat& depth_m, const Intrinsics& K, double min_depth, double max_depth, const DepthAlignOptions& o);

struct DepthAlignResult {
  bool ok = false;  // converged with enough associations (else T is the start)
  Pose T_cur_ref = Pose::Identity();
  int associations = 0;  // depth samples used in the last step
  int iterations = 0;
};

// Refines `T_cur_ref` (reference-camera points into the current camera); `K` the
// full-resolution intrinsics; `points` (reference camera) and `pixels` (current image) the
// keypoint matches.
DepthAlignResult alignWithDepth(const DepthSurface& ref, const DepthSurface& cur, const Intrinsics& K, const Pose& T_cur_ref,
                                const std::vector<Vec3>& points, const std::vector<Eigen::Vector2d>& pixels, const DepthAlignOptions& o);

}  // namespace bench
