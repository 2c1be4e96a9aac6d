#include "src/rgbd/keyframe_ba.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <stdexcept>

#include "src/sfm/bundle_adjustment.h"

namespace bench {

void KeyframeBaOptions::validate() const {
  if (!(depth_sigma >= 0)) throw std::invalid_argument("rgbd: depth_sigma must be at least 0");
  if (!(pixel_sigma > 0)) throw std::invalid_argument("rgbd: pixel_sigma must be above 0");
  if (!(huber > 0)) throw std::invalid_argument("rgbd: ba_huber must be above 0");
  if (iterations < 1) throw std::invalid_argument("rgbd: ba_iterations must be at least 1");
}

namespace {
int findRoot(std::vector<int>& parent, int x) {
  while (parent[static_cast<std::size_t>(x)] != x) {
    parent[static_cast<std::size_t>(x)] = parent[static_cast<std::size_t>(parent[static_cast<std::size_t>(x)])];
    x = parent[static_cast<std::size_t>(x)];
  }
  return x;
}
}  // namespace

KeyframeBaReport adjustKeyframes(std::vector<Pose>& world_from_cam, const std::vector<const RgbdFrame*>& frames,
                                 const std::vector<KeyframeLink>& links, const std::vector<char>& fixed, const Intrinsics& K,
                                 const KeyframeBaOptions& o) {
  o.validate();
  const std::size_t n = frames.size();
  if (world_from_cam.size() != n || fixed.size() != n) throw std::invalid_argument("adjustKeyframes: one pose and one fixed flag per keyframe");
  KeyframeBaReport rep;
  if (n < 2 || std::find(fixed.begin(), fixed.end(), 1) == fixed.end()) return rep;
  // One node per (keyframe, feature); matches join nodes into components.
  std::vector<int> offset(n + 1, 0);
  for (std::size_t k = 0; k < n; ++k) offset[k + 1] = offset[k] + static_cast<int>(frames[k]->features.keypoints.size());
  std::vector<int> parent(static_cast<std::size_t>(offset[n]));
  std::iota(parent.begin(), parent.end(), 0);
  for (const KeyframeLink& l : links) {
    if (l.a < 0 || l.b < 0 || static_cast<std::size_t>(l.a) >= n || static_cast<std::size_t>(l.b) >= n || l.a == l.b)
      throw std::invalid_argument("adjustKeyframes: a link names a keyframe that is not there");
    for (const auto& [fa, fb] : l.matches) {
      const int x = offset[static_cast<std::size_t>(l.a)] + fa, y = offset[static_cast<std::size_t>(l.b)] + fb;
      if (fa < 0 || fb < 0 || x >= offset[static_cast<std::size_t>(l.a) + 1] || y >= offset[static_cast<std::size_t>(l.b) + 1])
        throw std::invalid_argument("adjustKeyframes: a match names a feature that is not there");
      parent[static_cast<std::size_t>(findRoot(parent, x))] = findRoot(parent, y);
    }
  }
  // Components -> landmarks: members grouped by root, in node order.
  std::vector<std::vector<int>> members(parent.size());
  for (int x = 0; x < offset[n]; ++x) members[static_cast<std::size_t>(findRoot(parent, x))].push_back(x);
  std::vector<CameraPose> cams(n);
  for (std::size_t k = 0; k < n; ++k) {
    const Pose c = inverseRigid(world_from_cam[k]);
    cams[k].R = c.block<3, 3>(0, 0);
    cams[k].t = c.block<3, 1>(0, 3);
  }
  std::vector<Vec3> points;
  std::vector<BaObservation> candidates, obs;
  auto keyframeOf = [&](int x) { return static_cast<std::size_t>(std::upper_bound(offset.begin(), offset.end(), x) - offset.begin() - 1); };
  for (const std::vector<int>& m : members) {
    if (m.size() < 2) continue;
    bool ambiguous = false;
    for (std::size_t i = 1; i < m.size() && !ambiguous; ++i)
      for (std::size_t j = 0; j < i; ++j)
        if (keyframeOf(m[i]) == keyframeOf(m[j])) ambiguous = true;
    if (ambiguous) {
      ++rep.ambiguous;
      continue;
    }
    int first_depth = -1;
    for (int x : m)
      if (std::isfinite(frames[keyframeOf(x)]->points[static_cast<std::size_t>(x - offset[keyframeOf(x)])].z())) {
        first_depth = x;
        break;
      }
    if (first_depth < 0) continue;
    const std::size_t kd = keyframeOf(first_depth);
    const Vec3& Pc = frames[kd]->points[static_cast<std::size_t>(first_depth - offset[kd])];
    const int id = static_cast<int>(points.size());
    points.push_back(world_from_cam[kd].block<3, 3>(0, 0) * Pc + world_from_cam[kd].block<3, 1>(0, 3));
    std::vector<BaObservation> kept;
    for (int x : m) {
      const std::size_t k = keyframeOf(x);
      const std::size_t f = static_cast<std::size_t>(x - offset[k]);
      BaObservation ob;
      ob.camera = static_cast<int>(k);
      ob.point = id;
      ob.pixel = Eigen::Vector2d(frames[k]->features.keypoints[f].x, frames[k]->features.keypoints[f].y);
      ob.sigma = o.pixel_sigma;
      const double z = frames[k]->points[f].z();
      if (o.depth_sigma > 0 && std::isfinite(z)) {
        ob.depth = z;
        ob.depth_sigma = o.depth_sigma * z * z;
      }
      kept.push_back(ob);
    }
    if (kept.size() < 2) {
      points.pop_back();
      continue;
    }
    candidates.insert(candidates.end(), kept.begin(), kept.end());
  }
  // The first adjustment leaves out a point behind a camera, or far from where it projects with
  // the poses tracking found (a wrong match that joined two landmarks): farther than
  // max_initial_px, or than three times the median error where the poses are off by more.
  std::vector<double> err(candidates.size(), std::numeric_limits<double>::infinity());
  for (std::size_t i = 0; i < candidates.size(); ++i) {
    const CameraPose& c = cams[static_cast<std::size_t>(candidates[i].camera)];
    const Vec3& X = points[static_cast<std::size_t>(candidates[i].point)];
    if (c.toCamera(X).z() > 0) err[i] = reprojectionError(c, K, X, candidates[i].pixel);
  }
  double gate = o.max_initial_px;
  if (!err.empty()) {
    std::vector<double> sorted = err;
    std::nth_element(sorted.begin(), sorted.begin() + static_cast<std::ptrdiff_t>(sorted.size() / 2), sorted.end());
    gate = std::max(gate, 3 * sorted[sorted.size() / 2]);
  }
  for (std::size_t i = 0; i < candidates.size(); ++i)
    if (err[i] <= gate) obs.push_back(candidates[i]);
  if (obs.empty()) return rep;
  BaOptions bo;
  bo.fixed_cameras = fixed;
  bo.huber_px = o.huber;
  bo.huber_depth = o.huber;
  bo.max_iterations = o.iterations;
  bo.threads = o.threads;
  bo.dense = n <= 300;  // the reduced camera system of a few hundred keyframes is small
  Intrinsics k = K;
  bo.max_iterations = std::max(1, o.iterations / 3);  // only to tell the outliers
  const BaReport first = bundleAdjust(cams, points, obs, k, bo);
  bo.max_iterations = o.iterations;
  rep.initial_rmse_px = first.initial_rmse;
  // Then every candidate observation is judged by the adjusted landmarks and poses, and the
  // ones kept adjusted again: left out are observations farther than max_px from their
  // projection, and depth readings farther than max_depth_sigmas from the landmark (depth
  // edges, colour and depth not registered to each other), whose reprojection stays.
  std::vector<BaObservation> kept;
  std::vector<int> per_point(points.size(), 0);
  for (BaObservation ob : candidates) {
    const std::size_t c = static_cast<std::size_t>(ob.camera);
    const Vec3& X = points[static_cast<std::size_t>(ob.point)];
    if (!(cams[c].toCamera(X).z() > 0) || reprojectionError(cams[c], K, X, ob.pixel) > o.max_px) continue;
    if (ob.depth_sigma > 0 && std::abs(cams[c].toCamera(X).z() - ob.depth) > o.max_depth_sigmas * ob.depth_sigma) {
      ob.depth_sigma = 0;
      ++rep.rejected_depth;
    }
    ++per_point[static_cast<std::size_t>(ob.point)];
    kept.push_back(ob);
  }
  obs.clear();
  for (const BaObservation& ob : kept)
    if (per_point[static_cast<std::size_t>(ob.point)] >= 2) obs.push_back(ob);
  rep.rejected = static_cast<int>(candidates.size() - obs.size());
  for (int c : per_point) rep.landmarks += c >= 2 ? 1 : 0;
  rep.observations = static_cast<int>(obs.size());
  for (const BaObservation& ob : obs) rep.depth_observations += ob.depth_sigma > 0 ? 1 : 0;
  const BaReport second = bundleAdjust(cams, points, obs, k, bo);
  rep.final_rmse_px = second.final_rmse;
  for (std::size_t i = 0; i < n; ++i) world_from_cam[i] = inverseRigid(makePose(cams[i].R, cams[i].t));
  return rep;
}

}  // namespace bench
