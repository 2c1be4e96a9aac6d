#include "src/rgbd/motion.h"

#include <opencv2/calib3d.hpp>
#include <opencv2/core/eigen.hpp>
#include <stdexcept>

namespace bench {

void MotionOptions::validate() const {
  match.validate();
  if (!(pnp_px > 0)) throw std::invalid_argument("rgbd: pnp_px must be positive");
  if (min_inliers < 6) throw std::invalid_argument("rgbd: min_inliers must be at least 6");
  if (iterations < 10) throw std::invalid_argument("rgbd: iterations must be at least 10");
}

MotionResult estimateMotion(const RgbdFrame& ref, const FeatureIndex& ref_index, const RgbdFrame& cur, const FeatureIndex& cur_index,
                            const PinholeK& K, const MotionOptions& o, unsigned seed) {
  MotionResult r;
  const std::vector<FeatureMatch> m = matchFeatures(ref.features, ref_index, cur.features, cur_index, o.match);
  std::vector<cv::Point3d> obj;
  std::vector<cv::Point2d> img;
  for (const FeatureMatch& x : m) {
    const Vec3& X = ref.points[static_cast<std::size_t>(x.a)];
    if (!std::isfinite(X.z())) continue;
    const SurfKeypoint& k = cur.features.keypoints[static_cast<std::size_t>(x.b)];
    obj.emplace_back(X.x(), X.y(), X.z());
    img.emplace_back(k.x, k.y);
  }
  r.matches = static_cast<int>(obj.size());
  if (r.matches < o.min_inliers) {
    r.failure = "too few matches with depth (" + std::to_string(r.matches) + ")";
    return r;
  }
  const cv::Matx33d Km(K.fx, 0, K.cx, 0, K.fy, K.cy, 0, 0, 1);
  cv::Mat rvec, tvec, inl;
  cv::theRNG().state = seed ? seed : 1;
  if (!cv::solvePnPRansac(obj, img, Km, cv::noArray(), rvec, tvec, false, o.iterations, static_cast<float>(o.pnp_px), 0.99, inl,
                          cv::SOLVEPNP_AP3P) ||
      inl.rows < o.min_inliers) {
    r.failure = "PnP RANSAC: " + std::to_string(inl.rows) + " inliers of " + std::to_string(r.matches);
    return r;
  }
  std::vector<cv::Point3d> o2;
  std::vector<cv::Point2d> i2;
  for (int k = 0; k < inl.rows; ++k) {
    o2.push_back(obj[static_cast<std::size_t>(inl.at<int>(k))]);
    i2.push_back(img[static_cast<std::size_t>(inl.at<int>(k))]);
  }
  cv::solvePnPRefineLM(o2, i2, Km, cv::noArray(), rvec, tvec);
  cv::Mat R;
  cv::Rodrigues(rvec, R);
  Eigen::Matrix3d Re;
  cv::cv2eigen(R, Re);
  r.T_cur_ref = makePose(Re, Vec3(tvec.at<double>(0), tvec.at<double>(1), tvec.at<double>(2)));
  r.inliers = inl.rows;
  r.ok = r.T_cur_ref.allFinite();
  if (!r.ok) r.failure = "non-finite pose";
  return r;
}

}  // namespace bench
