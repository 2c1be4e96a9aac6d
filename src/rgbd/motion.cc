#include "src/rgbd/motion.h"

#include "src/sfm/two_view.h"

#include <stdexcept>

namespace bench {

MotionResult estimateMotion(const RgbdFrame& ref, const FeatureIndex& ref_index, const RgbdFrame& cur, const FeatureIndex& cur_index,
                            const Intrinsics& K, const MotionOptions& o, unsigned seed) {
  MotionResult r;
  const std::vector<FeatureMatch> m = matchFeatures(ref.features, ref_index, cur.features, cur_index, o.match);
  std::vector<cv::Point3d> obj;
  std::vector<cv::Point2d> img;
  std::vector<std::pair<int, int>> pairs;
  for (const FeatureMatch& x : m) {
    const Vec3& X = ref.points[static_cast<std::size_t>(x.a)];
    if (!std::isfinite(X.z())) continue;
    const SurfKeypoint& k = cur.features.keypoints[static_cast<std::size_t>(x.b)];
    obj.emplace_back(X.x(), X.y(), X.z());
    img.emplace_back(k.x, k.y);
    pairs.emplace_back(x.a, x.b);
  }
  r.matches = static_cast<int>(obj.size());
  if (r.matches < o.min_inliers) {
    r.failure = "too few matches with depth (" + std::to_string(r.matches) + ")";
    return r;
  }
  const PnpResult pnp = solvePnpRobust(obj, img, K, o.pnp_px, o.iterations, 0.99, o.min_inliers, seed);
  if (!pnp.ok) {
    r.failure = "PnP RANSAC: " + std::to_string(pnp.inliers.size()) + " inliers of " + std::to_string(r.matches);
    return r;
  }
  r.T_cur_ref = makePose(pnp.cam_from_world.R, pnp.cam_from_world.t);
  if (o.align.enabled) {
    std::vector<Vec3> X;
    std::vector<Eigen::Vector2d> x;
    for (int i : pnp.inliers) {
      const std::size_t k = static_cast<std::size_t>(i);
      X.emplace_back(obj[k].x, obj[k].y, obj[k].z);
      x.emplace_back(img[k].x, img[k].y);
    }
    const DepthAlignResult a = alignWithDepth(ref.surface, cur.surface, K, r.T_cur_ref, X, x, o.align);
    if (a.ok) r.T_cur_ref = a.T_cur_ref;
    r.depth_aligned = a.ok;
  }
  r.inliers = static_cast<int>(pnp.inliers.size());
  for (int i : pnp.inliers) r.inlier_matches.push_back(pairs[static_cast<std::size_t>(i)]);
  r.ok = true;
  return r;
}

}  // namespace bench
