#pragma once
// Bundle adjustment with Ceres: camera poses (angle-axis + translation, world-to-camera) and 3D
// points minimise the robust (Huber) reprojection error; intrinsics fixed unless asked for.
#include <vector>

#include "src/sfm/two_view.h"

namespace bench {

struct BaObservation {
  int camera;  // index into poses
  int point;   // index into points
  Eigen::Vector2d pixel;
  double sigma = 1.0;  // expected localisation error (pixels): residuals are divided by it
  // A depth reading of the point in this camera (RGB-D), with its standard deviation: when
  // depth_sigma > 0, also the residual (z of the point in the camera - depth) / depth_sigma.
  double depth = 0, depth_sigma = 0;
};

struct BaOptions {
  std::vector<char> fixed_cameras;  // per camera; empty = none fixed
  std::vector<char> fixed_points;   // per point; empty = none fixed
  int gauge_camera = -1;            // a camera whose largest translation coordinate is held (scale gauge)
  bool refine_intrinsics = false;   // focal lengths and principal point (shared)
  double huber_px = 2.0;
  double huber_depth = 2.0;  // Huber scale of the whitened depth residuals (in sigmas)
  int max_iterations = 50;
  int threads = 1;
  bool dense = false;  // dense Schur complement (faster for up to a few hundred cameras) instead of sparse
};

struct BaReport {
  double initial_rmse = 0, final_rmse = 0;  // pixels, over all observations
  int iterations = 0;
  bool converged = false;
};

BaReport bundleAdjust(std::vector<CameraPose>& poses, std::vector<Vec3>& points, const std::vector<BaObservation>& obs, Intrinsics& K,
                      const BaOptions& o);

}  // namespace bench
