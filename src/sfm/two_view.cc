#include "src/sfm/two_view.h"

#include <Eigen/SVD>
#include <cmath>
#include <opencv2/calib3d.hpp>
#include <opencv2/core/eigen.hpp>

namespace bench {

TwoViewResult verifyTwoView(const std::vector<cv::Point2f>& a, const std::vector<cv::Point2f>& b, const Intrinsics& K, double threshold_px,
                            unsigned seed, bool with_pose) {
  TwoViewResult r;
  if (a.size() < 8) return r;
  cv::theRNG().state = seed ? seed : 1;
  const cv::Matx33d Km(K.fx, 0, K.cx, 0, K.fy, K.cy, 0, 0, 1);
  cv::Mat mask;
  // Five-point minimal solver inside MSAC (truncated quadratic score), OpenCV's USAC framework.
  cv::UsacParams up;
  up.confidence = 0.999;
  up.isParallel = false;
  up.maxIterations = 2000;
  up.score = cv::SCORE_METHOD_MSAC;
  up.sampler = cv::SAMPLING_UNIFORM;
  up.loMethod = cv::LOCAL_OPTIM_INNER_LO;
  up.loIterations = 10;
  up.loSampleSize = 14;
  up.neighborsSearch = cv::NEIGH_GRID;
  up.randomGeneratorState = static_cast<int>(seed & 0x7fffffff);
  up.threshold = threshold_px;
  cv::Mat E = cv::findEssentialMat(a, b, Km, Km, cv::noArray(), cv::noArray(), mask, up);
  if (E.empty() || E.rows != 3) return r;
  cv::cv2eigen(E, r.essential);
  if (with_pose) {
    cv::Mat R, t, pose_mask = mask.clone();
    const int good = cv::recoverPose(E, a, b, Km, R, t, pose_mask);
    Eigen::Matrix3d Re;
    Eigen::Vector3d te;
    cv::cv2eigen(R, Re);
    cv::cv2eigen(t, te);
    r.second_from_first.R = Re;
    r.second_from_first.t = te;
    r.has_pose = true;
    if (good < 5) return r;
    mask = pose_mask;
    r.homography_inliers = homographyInliers(a, b, threshold_px);
  }
  for (int i = 0; i < mask.rows; ++i)
    if (mask.at<uchar>(i)) r.inliers.push_back(i);
  r.ok = true;
  return r;
}

int homographyInliers(const std::vector<cv::Point2f>& a, const std::vector<cv::Point2f>& b, double threshold_px) {
  if (a.size() < 4) return 0;
  cv::Mat hmask;
  const cv::Mat H = cv::findHomography(a, b, cv::RANSAC, threshold_px, hmask, 1000, 0.999);
  return H.empty() ? 0 : cv::countNonZero(hmask);
}

Mat3 fundamentalOf(const Mat3& essential, const Intrinsics& K) {
  Mat3 Ki;
  Ki << 1 / K.fx, 0, -K.cx / K.fx, 0, 1 / K.fy, -K.cy / K.fy, 0, 0, 1;
  return Ki.transpose() * essential * Ki;
}

CameraPose poseOfEssential(const Mat3& essential, const std::vector<cv::Point2f>& a, const std::vector<cv::Point2f>& b, const Intrinsics& K) {
  const cv::Matx33d Km(K.fx, 0, K.cx, 0, K.fy, K.cy, 0, 0, 1);
  cv::Mat E, R, t;
  cv::eigen2cv(essential, E);
  cv::recoverPose(E, a, b, Km, R, t);
  CameraPose p;
  cv::cv2eigen(R, p.R);
  cv::cv2eigen(t, p.t);
  return p;
}

bool inFrontOfBoth(const CameraPose& second, const Intrinsics& K, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  // Rays d1 from the first centre (0) and d2 from the second's (c2): the closest points
  // s d1 ~ c2 + u d2 must have s > 0 and u > 0.
  const Vec3 d1((a.x() - K.cx) / K.fx, (a.y() - K.cy) / K.fy, 1.0);
  const Vec3 d2 = second.R.transpose() * Vec3((b.x() - K.cx) / K.fx, (b.y() - K.cy) / K.fy, 1.0);
  const Vec3 c2 = second.centre();
  const double aa = d1.dot(d1), ab = d1.dot(d2), bb = d2.dot(d2), ac = d1.dot(c2), bc = d2.dot(c2);
  const double den = aa * bb - ab * ab;
  if (!(std::abs(den) > 1e-12)) return false;  // parallel rays: no point
  const double s = (ac * bb - ab * bc) / den, u = (ab * ac - aa * bc) / den;
  return s > 0 && u > 0;
}

PnpResult solvePnpRobust(const std::vector<cv::Point3d>& object, const std::vector<cv::Point2d>& image, const Intrinsics& K, double threshold_px,
                         int iterations, double confidence, int min_inliers, unsigned seed) {
  PnpResult r;
  if (static_cast<int>(object.size()) < std::max(4, min_inliers)) return r;
  const cv::Matx33d Km(K.fx, 0, K.cx, 0, K.fy, K.cy, 0, 0, 1);
  cv::Mat rvec, tvec, inl;
  cv::theRNG().state = seed ? seed : 1;
  if (!cv::solvePnPRansac(object, image, Km, cv::noArray(), rvec, tvec, false, iterations, static_cast<float>(threshold_px), confidence, inl,
                          cv::SOLVEPNP_AP3P))
    return r;
  for (int k = 0; k < inl.rows; ++k) r.inliers.push_back(inl.at<int>(k));
  if (static_cast<int>(r.inliers.size()) < min_inliers) return r;
  std::vector<cv::Point3d> o2;
  std::vector<cv::Point2d> i2;
  for (int k : r.inliers) {
    o2.push_back(object[static_cast<std::size_t>(k)]);
    i2.push_back(image[static_cast<std::size_t>(k)]);
  }
  cv::solvePnPRefineLM(o2, i2, Km, cv::noArray(), rvec, tvec);
  cv::Mat R;
  cv::Rodrigues(rvec, R);
  Eigen::Matrix3d Re;
  cv::cv2eigen(R, Re);
  r.cam_from_world.R = Re;
  r.cam_from_world.t = Vec3(tvec.at<double>(0), tvec.at<double>(1), tvec.at<double>(2));
  r.ok = r.cam_from_world.R.allFinite() && r.cam_from_world.t.allFinite();
  return r;
}

bool triangulateDlt(const std::vector<CameraPose>& poses, const std::vector<Eigen::Vector2d>& pixels, const Intrinsics& K, Vec3& X) {
  const std::size_t n = poses.size();
  if (n < 2 || pixels.size() != n) return false;
  Eigen::MatrixXd A(2 * n, 4);
  for (std::size_t i = 0; i < n; ++i) {
    Eigen::Matrix<double, 3, 4> P;
    P.block<3, 3>(0, 0) = poses[i].R;
    P.block<3, 1>(0, 3) = poses[i].t;
    const Vec3 x = K.ray(pixels[i].x(), pixels[i].y());  // normalised coordinates
    A.row(static_cast<Eigen::Index>(2 * i)) = x.x() * P.row(2) - P.row(0);
    A.row(static_cast<Eigen::Index>(2 * i + 1)) = x.y() * P.row(2) - P.row(1);
  }
  Eigen::JacobiSVD<Eigen::MatrixXd> svd(A, Eigen::ComputeFullV);
  const Eigen::Vector4d h = svd.matrixV().col(3);
  if (std::abs(h[3]) < 1e-12) return false;
  X = h.head<3>() / h[3];
  return X.allFinite();
}

double reprojectionError(const CameraPose& p, const Intrinsics& K, const Vec3& X, const Eigen::Vector2d& px) {
  const Vec3 c = p.toCamera(X);
  if (c.z() <= 1e-9) return 1e9;
  return (K.project(c) - px).norm();
}

double triangulationAngle(const std::vector<Vec3>& centres, const Vec3& X) {
  double best = 0;
  for (std::size_t i = 0; i < centres.size(); ++i)
    for (std::size_t j = i + 1; j < centres.size(); ++j) {
      const Vec3 a = (centres[i] - X).normalized(), b = (centres[j] - X).normalized();
      best = std::max(best, std::acos(std::clamp(a.dot(b), -1.0, 1.0)));
    }
  return best;
}

}  // namespace bench
