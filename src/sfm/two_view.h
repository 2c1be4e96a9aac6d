#pragma once
// Two-view and multi-view geometry for the incremental SfM baseline: geometric verification
// (five-point essential matrix inside MSAC), relative pose (SVD decomposition with the
// cheirality check), triangulation (linear DLT over any number of views) and reprojection.
// Numerics only. Pixels use the centre-of-first-pixel-at-0 convention. Poses are named by what
// they map, as COLMAP names them: cam_from_world takes world points into the camera
// (x_cam = R x_world + t), world_from_cam the other way (the trajectories' convention).
#include <opencv2/core.hpp>
#include <vector>

#include "src/core/camera.h"
#include "src/core/geometry.h"

namespace bench {

// A camera as cam_from_world (R, t): the pose of every camera in the SfM numerics.
struct CameraPose {
  Mat3 R = Mat3::Identity();
  Vec3 t = Vec3::Zero();
  Vec3 centre() const { return -R.transpose() * t; }
  Vec3 toCamera(const Vec3& X) const { return R * X + t; }
};

struct TwoViewResult {
  bool ok = false;
  std::vector<int> inliers;       // indices into the input correspondences
  Mat3 essential = Mat3::Zero();  // x_b^T K^-T E K^-1 x_a = 0 (pixels)
  CameraPose second_from_first;   // the second camera, the first at identity; |t| = 1
  int homography_inliers = 0;
  // with_pose: an essential matrix was found. Without `ok`, fewer than 5 of its inliers lie in
  // front of both cameras within 50 baselines: too little baseline.
  bool has_pose = false;
};

// Essential matrix by the five-point algorithm inside MSAC (OpenCV's USAC_MSAC), threshold in
// pixels; then the pose with the most points in front of both cameras.
TwoViewResult verifyTwoView(const std::vector<cv::Point2f>& a, const std::vector<cv::Point2f>& b, const Intrinsics& K, double threshold_px,
                            unsigned seed, bool with_pose);

// How many of the correspondences one homography explains within threshold_px (RANSAC on
// OpenCV's thread-local generator, cv::theRNG()): a pair it explains has too little baseline,
// or sees a plane.
int homographyInliers(const std::vector<cv::Point2f>& a, const std::vector<cv::Point2f>& b, double threshold_px);

// The fundamental matrix of a verified pair (pixels: x_b^T F x_a = 0).
Mat3 fundamentalOf(const Mat3& essential, const Intrinsics& K);
// The second camera of an essential matrix (the first at identity, |t| = 1): of its four
// decompositions, the one with the most of the correspondences in front of both cameras.
CameraPose poseOfEssential(const Mat3& essential, const std::vector<cv::Point2f>& a, const std::vector<cv::Point2f>& b, const Intrinsics& K);
// Whether the ray pair of a correspondence meets in front of both cameras (midpoint
// triangulation; `second` as poseOfEssential gives it).
bool inFrontOfBoth(const CameraPose& second, const Intrinsics& K, const Eigen::Vector2d& a, const Eigen::Vector2d& b);

struct PnpResult {
  bool ok = false;
  CameraPose cam_from_world;  // the object's frame is the world
  std::vector<int> inliers;   // indices into the correspondences
};

// PnP RANSAC (P3P minimal solver, threshold in pixels), then Levenberg-Marquardt refinement on
// the inliers. `ok` when at least min_inliers agree.
PnpResult solvePnpRobust(const std::vector<cv::Point3d>& object, const std::vector<cv::Point2d>& image, const Intrinsics& K, double threshold_px,
                         int iterations, double confidence, int min_inliers, unsigned seed);

// Linear (DLT) triangulation from two or more views; false when degenerate.
bool triangulateDlt(const std::vector<CameraPose>& poses, const std::vector<Eigen::Vector2d>& pixels, const Intrinsics& K, Vec3& X);

double reprojectionError(const CameraPose& p, const Intrinsics& K, const Vec3& X, const Eigen::Vector2d& px);
// Largest angle (radians) between the rays from the camera centres to X.
double triangulationAngle(const std::vector<Vec3>& centres, const Vec3& X);

}  // namespace bench
