#pragma once
// An RGB-D frame for the odometry: SURF keypoints on the colour image, each lifted to 3D in the
// camera frame with the registered depth. Numerics only.
#include <opencv2/core.hpp>
#include <vector>

#include "src/features/surf.h"
#include "src/rgbd/depth_alignment.h"
#include "src/sfm/two_view.h"
#include "src/util/option_table.h"
#include "src/rgbd/rgbd_options.h"

namespace bench {

// Depth (metres) at a sub-pixel position: the nearest valid reading within a 3x3 neighbourhood
// (or bilinear), 0 when none is valid.
double depthAt(const cv::Mat& depth_m, double x, double y, const DepthLiftOptions& o);

// Back-projection of a pixel with depth z into the camera frame.
inline Vec3 backProject(const Intrinsics& K, double x, double y, double z) { return K.ray(x, y) * z; }
inline Eigen::Vector3f backProjectF(const Intrinsics& K, double x, double y, double z) { return backProject(K, x, y, z).cast<float>(); }

struct RgbdFrame {
  SurfFeatures features;
  std::vector<Vec3> points;  // camera frame; NaN where the keypoint has no valid depth
  int valid = 0;             // keypoints with a 3D point
  DepthSurface surface;      // for the motion's depth alignment (made by RgbdOdometry::prepare when it is on)
};

RgbdFrame makeRgbdFrame(const cv::Mat& gray, const cv::Mat& depth_m, const Intrinsics& K, const SurfOptions& so, const DepthLiftOptions& lo);

}  // namespace bench
