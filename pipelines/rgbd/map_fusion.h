#pragma once
// The map of the RGB-D pipelines: keyframe depth back-projected into a coloured cloud in the
// world frame, fused with PCL (voxel grid, optional statistical outlier removal). PCL stays in
// this one translation unit.
#include <opencv2/core.hpp>
#include <vector>

#include "src/io/ply.h"
#include "src/rgbd/rgbd_frame.h"

namespace bench {

struct FusionOptions {
  double voxel = 0.02;  // leaf size, metres
  int pixel_step = 4;   // back-project every n-th pixel of a keyframe
  bool outlier_removal = false;
  int sor_neighbours = 20;
  double sor_stddev = 2.0;
  double min_depth = 0.2, max_depth = 6.0;
  static const OptionTable<FusionOptions>& table();  // its rows of the rgbd pipeline's table
  void validate() const;                             // the table's check, then what the pipeline sets (sor_neighbours, the depth range)
};

// Sparse samples of one keyframe, in its camera frame.
struct KeyframeSamples {
  std::vector<Eigen::Vector3f> points;
  std::vector<std::array<std::uint8_t, 3>> colors;  // RGB
};

KeyframeSamples sampleKeyframe(const cv::Mat& color_bgr, const cv::Mat& depth_m, const Intrinsics& K, const FusionOptions& o);

// Transforms each keyframe's samples by its camera-to-world pose and fuses them.
PointCloud fuseMap(const std::vector<KeyframeSamples>& keyframes, const std::vector<Pose>& world_from_cam, const FusionOptions& o);

}  // namespace bench
