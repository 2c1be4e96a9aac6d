#pragma once
// The map of the RGB-D pipelines: keyframe depth back-projected into a coloured cloud in the
// world frame, fused with PCL (voxel grid, optional statistical outlier removal). PCL stays in
// this one translation unit.
#include <opencv2/core.hpp>
#include <vector>

#include "pipelines/rgbd/rgbd_options.h"
#include "src/io/ply.h"
#include "src/rgbd/rgbd_frame.h"

namespace bench {

// Sparse samples of one keyframe, in its camera frame.
struct KeyframeSamples {
  std::vector<Eigen::Vector3f> points;
  std::vector<std::array<std::uint8_t, 3>> colors;  // RGB
};

KeyframeSamples sampleKeyframe(const cv::Mat& color_bgr, const cv::Mat& depth_m, const Intrinsics& K, const FusionOptions& o);

// Transforms each keyframe's samples by its camera-to-world pose and fuses them.
PointCloud fuseMap(const std::vector<KeyframeSamples>& keyframes, const std::vector<Pose>& world_from_cam, const FusionOptions& o);

}  // namespace bench
