#include "src/rgbd/keyframe_ba.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "src/core/stats.h"
#include "src/sfm/bundle_adjustment.h"

namespace bench {

namespace {
// The noise of the first adjustment's residuals, robustly (medians: a wrong match does not move
// them), and scaled up for the unknowns they absorb (a landmark's 3 coordinates, a free keyframe's
// 6), spread over all residuals alike: sqrt(residuals / (residuals - unknowns)). A pixel error's
// length has the median sigma * sqrt(2 ln 2) (Rayleigh), a depth error's absolute value 0.6745
// sigma. Depth errors are divided by z^2 (the noise model's growth), so the figure is the noise at
// 1 m. Left as given when there are too few residuals to tell (or no depth readings).
void estimateNoise(const std::vector<CameraPose>& cams, const std::vector<Vec3>& points, const std::vector<BaObservation>& obs, const Intrinsics& K,
                   const std::vector<char>& fixed, double& pixel_sigma, double& depth_sigma) {
  constexpr std::size_t kMinResiduals = 50;
  std::vector<double> px, dz;
  std::vector<char> point_used(points.size(), 0), cam_used(cams.size(), 0);
  for (const BaObservation& ob : obs) {
    const std::size_t c = static_cast<std::size_t>(ob.camera);
    const Vec3& X = points[static_cast<std::size_t>(ob.point)];
    px.push_back(reprojectionError(cams[c], K, X, ob.pixel));
    if (ob.depth_sigma > 0) dz.push_back(std::abs(cams[c].toCamera(X).z() - ob.depth) / (ob.depth * ob.depth));
    point_used[static_cast<std::size_t>(ob.point)] = 1;
    cam_used[c] = 1;
  }
  double unknowns = 0;
  for (char u : point_used) unknowns += u ? 3 : 0;
  for (std::size_t c = 0; c < cams.size(); ++c) unknowns += cam_used[c] && !fixed[c] ? 6 : 0;
  const double residuals = 2.0 * static_cast<double>(px.size()) + static_cast<double>(dz.size());
  if (px.size() < kMinResiduals || !(residuals > 2 * unknowns)) return;
  const double inflate = std::sqrt(residuals / (residuals - unknowns));
  constexpr double kMinPixelSigma = 0.02, kMinDepthSigma = 1e-5;  // floors: exact synthetic data
  pixel_sigma = std::max(kMinPixelSigma, inflate * percentile(std::move(px), 50) / std::sqrt(2 * std::log(2.0)));
  if (dz.size() >= kMinResiduals && depth_sigma > 0) depth_sigma = std::max(kMinDepthSigma, inflate * percentile(std::move(dz), 50) / 0.6745);
}
}  // namespace

KeyframeBaReport adjustKeyframes(std::vector<Pose>& world_from_cam, const std::vector<const RgbdFrame*>& frames,
                                 const std::vector<VerifiedPair>& links, const std::vector<char>& fixed, const Intrinsics& K,
                                 const KeyframeBaOptions& o) {
  o.validate();
  const std::size_t n = frames.size();
  if (world_from_cam.size() != n || fixed.size() != n) throw std::invalid_argument("adjustKeyframes: one pose and one fixed flag per keyframe");
  KeyframeBaReport rep;
  if (n < 2 || std::find(fixed.begin(), fixed.end(), 1) == fixed.end()) return rep;
  // Landmarks: the components of the keyframes' matches, as the SfM's tracks (a component with
  // two features of one keyframe is dropped; a match naming a missing feature is an error).
  std::vector<int> keypoints(n);
  for (std::size_t k = 0; k < n; ++k) keypoints[k] = static_cast<int>(frames[k]->features.keypoints.size());
  const FeatureTracks tracks = buildTracks(keypoints, links, false);
  rep.ambiguous = tracks.ambiguous_components;
  std::vector<CameraPose> cams(n);
  for (std::size_t k = 0; k < n; ++k) {
    const Pose c = inverseRigid(world_from_cam[k]);
    cams[k].R = c.block<3, 3>(0, 0);
    cams[k].t = c.block<3, 1>(0, 3);
  }
  std::vector<Vec3> points;
  std::vector<BaObservation> candidates, obs;
  auto pointOf = [&](const Feature& f) -> const Vec3& {
    return frames[static_cast<std::size_t>(f.first)]->points[static_cast<std::size_t>(f.second)];
  };
  for (const std::vector<Feature>& track : tracks.tracks) {
    const auto first_depth = std::find_if(track.begin(), track.end(), [&](const Feature& f) { return std::isfinite(pointOf(f).z()); });
    if (first_depth == track.end()) continue;
    const std::size_t kd = static_cast<std::size_t>(first_depth->first);
    const int id = static_cast<int>(points.size());
    points.push_back(world_from_cam[kd].block<3, 3>(0, 0) * pointOf(*first_depth) + world_from_cam[kd].block<3, 1>(0, 3));
    for (const auto& [k, f] : track) {
      const SurfKeypoint& kp = frames[static_cast<std::size_t>(k)]->features.keypoints[static_cast<std::size_t>(f)];
      BaObservation ob;
      ob.camera = k;
      ob.point = id;
      ob.pixel = Eigen::Vector2d(kp.x, kp.y);
      ob.sigma = o.pixel_sigma;
      const double z = pointOf({k, f}).z();
      if (o.depth_sigma > 0 && std::isfinite(z)) {
        ob.depth = z;
        ob.depth_sigma = o.depth_sigma * z * z;
      }
      candidates.push_back(ob);
    }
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
  bo.threads = o.threads;
  bo.dense = n <= 300;  // the reduced camera system of a few hundred keyframes is small
  Intrinsics k = K;
  bo.max_iterations = std::max(1, o.iterations / 3);  // only to tell the outliers
  const BaReport first = bundleAdjust(cams, points, obs, k, bo);
  bo.max_iterations = o.iterations;
  rep.initial_rmse_px = first.initial_rmse;
  rep.pixel_sigma = o.pixel_sigma;
  rep.depth_sigma = o.depth_sigma;
  if (o.estimate_noise) estimateNoise(cams, points, obs, K, fixed, rep.pixel_sigma, rep.depth_sigma);
  // Then every candidate observation is judged by the adjusted landmarks and poses, and the
  // ones kept adjusted again: left out are observations farther than max_px from their
  // projection, and depth readings farther than max_depth_sigmas from the landmark (depth
  // edges, colour and depth not registered to each other), whose reprojection stays.
  std::vector<BaObservation> kept;
  std::vector<int> per_point(points.size(), 0);
  for (BaObservation ob : candidates) {
    ob.sigma = rep.pixel_sigma;
    if (ob.depth_sigma > 0) ob.depth_sigma = rep.depth_sigma * ob.depth * ob.depth;
    const std::size_t c = static_cast<std::size_t>(ob.camera);
    const Vec3& X = points[static_cast<std::size_t>(ob.point)];
    const double z = cams[c].toCamera(X).z();
    if (!(z > 0) || reprojectionError(cams[c], K, X, ob.pixel) > o.max_px) continue;
    if (ob.depth_sigma > 0 && std::abs(z - ob.depth) > o.max_depth_sigmas * ob.depth_sigma) {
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
  rep.adjusted = true;
  for (std::size_t i = 0; i < n; ++i) world_from_cam[i] = inverseRigid(makePose(cams[i].R, cams[i].t));
  return rep;
}

}  // namespace bench
