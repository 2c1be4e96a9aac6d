#include "src/sfm/mapper.h"

#include <chrono>
#include <limits>
#include <numeric>
#include <opencv2/calib3d.hpp>
#include <opencv2/core/eigen.hpp>
#include <random>
#include <stdexcept>
#include <tuple>

#include "src/core/stats.h"
#include "src/core/two_nearest.h"
#include "src/sfm/next_image.h"
#include "src/sfm/triangulation.h"

namespace bench {
namespace {

double now() { return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count(); }

}  // namespace

IncrementalMapper::IncrementalMapper(const std::vector<std::vector<Eigen::Vector2d>>& kps, const std::vector<VerifiedPair>& pairs,
                                     const Intrinsics& K, const IncrementalOptions& o, const std::vector<std::vector<float>>& scales,
                                     const std::vector<cv::Mat>& descriptors)
    : kps_(kps), pairs_(pairs), o_(o), scales_(scales), desc_(descriptors) {
  rec_.K = K;
  const std::size_t n = kps.size();
  rec_.registered.assign(n, 0);
  rec_.cam_from_world.resize(n);
  rec_.failure.assign(n, "");
  filter_px_ = o.reproj_px;
  asked_init_ = o.init;
  for (const auto& k : kps) counts_.push_back(static_cast<int>(k.size()));
  tracks_ = buildTracks(counts_, pairs, o.resolve_ambiguous, o.ambiguous_max_per_image, o.min_track_length);
  rec_.ambiguous_tracks = tracks_.ambiguous_components;
  track_points_.assign(tracks_.tracks.size(), {});
}

std::string IncrementalMapper::start() {
  o_.init = asked_init_;
  rec_.init_relaxations = rec_.parallax_relaxations = 0;
  const double parallax = asked_init_.min_parallax_deg;
  std::string no_init = initialiseAtParallax(parallax);
  const std::string first_reason = no_init;
  // As COLMAP's mapper does when no pair can start a model: the pair's thresholds halved, at
  // most kInitRelaxations times and not below kInitFloor (weak texture, small images).
  while (!no_init.empty() && rec_.init_relaxations < kInitRelaxations) {
    InitialPairOptions& i = o_.init;
    const InitialPairOptions before = i;
    i.min_matches = std::max(kInitFloor, i.min_matches / 2);
    i.min_inliers = std::max(kInitFloor, i.min_inliers / 2);
    i.min_points = std::max(kInitFloor, i.min_points / 2);
    if (i.min_matches == before.min_matches && i.min_inliers == before.min_inliers && i.min_points == before.min_points) break;
    ++rec_.init_relaxations;
    no_init = initialiseAtParallax(parallax);
  }
  if (!no_init.empty() && rec_.init_relaxations > 0)
    no_init = first_reason + "; nor with its thresholds halved " + std::to_string(rec_.init_relaxations) + " times (" +
              std::to_string(o_.init.min_matches) + " matches, " + std::to_string(o_.init.min_inliers) + " inliers, " +
              std::to_string(o_.init.min_points) + " points): " + no_init;
  if (!no_init.empty() && parallax > 0)
    no_init += " (at each of these, init_min_parallax_deg " + optionNumberText(parallax) + " was halved, then dropped)";
  if (!no_init.empty() && !spent_pairs_.empty())
    no_init += " (after " + std::to_string(spent_pairs_.size()) + " initial pairs whose model registered no third image)";
  return no_init;
}

void IncrementalMapper::grow(double t0) {
  int since_global = 0, at_global = 2;  // images registered since the last global adjustment, and at it (the initial pair's)
  std::set<int> rejected;               // images that failed since the last model change
  while (true) {
    const int next = nextImage(rejected);
    if (next < 0) break;
    if (!registerImage(next)) {
      rejected.insert(next);
      continue;
    }
    rejected.clear();
    rec_.registration_s.push_back(now() - t0);
    triangulateNew(next);
    localAdjust(next);
    const int registered = static_cast<int>(rec_.registration_s.size());  // with the initial pair
    if (o_.globalAdjustmentDue(++since_global, registered, at_global)) {
      globalAdjust();
      since_global = 0;
      at_global = registered;
    }
  }
}

Reconstruction IncrementalMapper::run() {
  const double t0 = now();
  t_init_ = t0;
  std::string no_init = start();
  // A model that registers no image beyond its initial pair (the pair's points are in tracks
  // the other images hardly share) is no model: as COLMAP's mapper does, it is dropped and the
  // next pair starts one, at most kModelRestarts times.
  while (no_init.empty()) {
    grow(t0);
    const bool alone = rec_.registration_s.size() == 2 && rec_.registered.size() > 2;
    if (!alone || static_cast<int>(spent_pairs_.size()) == kModelRestarts) break;
    spent_pairs_.insert(init_index_);
    resetModel();
    no_init = start();
  }
  rec_.model_restarts = static_cast<int>(spent_pairs_.size());
  if (!no_init.empty()) {
    for (auto& f : rec_.failure)
      if (f.empty() || !spent_pairs_.empty()) f = "no initial pair: " + no_init;
    rec_.mapping_s = now() - t0 - rec_.ba_s;
    return rec_;
  }
  globalAdjust();
  // Final refinement: a tighter outlier threshold, then adjust, re-triangulate, adjust.
  filter_px_ = o_.final_reproj_px;
  filterOutliers();
  if (o_.complete_tracks) completeTracks();
  if (o_.continue_tracks) continueTracks();
  globalAdjust();
  globalAdjust();
  for (std::size_t i = 0; i < rec_.registered.size(); ++i)
    if (!rec_.registered[i] && rec_.failure[i].empty())
      rec_.failure[i] = "not registered: no 2D-3D correspondences through tracks";
    else if (rec_.registered[i])
      rec_.failure[i].clear();
  compact();
  rec_.mapping_s = now() - t0 - rec_.ba_s;
  return rec_;
}

std::string IncrementalMapper::initialise() {
  const double verify_px = o_.init_verify_px > 0 ? o_.init_verify_px : o_.reproj_px / 4.0;
  const std::vector<std::size_t> candidates = initialPairCandidates(pairs_, o_.init);
  if (candidates.empty()) return "no image pair has " + std::to_string(o_.init.min_matches) + " verified matches (init_min_matches)";
  std::string first_reason;
  int tried = 0, planar = 0, narrow = 0;
  const double narrow_deg = std::max(o_.min_angle_deg, o_.init.min_parallax_deg);  // a refused pair below it is not counted
  for (std::size_t c : candidates) {
    if (tried >= o_.init.candidates) break;
    if (spent_pairs_.count(c)) continue;  // its model registered nothing more: tried already
    const VerifiedPair& p = pairs_[c];
    std::vector<cv::Point2f> a, b;
    for (const auto& m : p.matches) {
      const auto& x = kps_[static_cast<std::size_t>(p.a)][static_cast<std::size_t>(m.first)];
      const auto& y = kps_[static_cast<std::size_t>(p.b)][static_cast<std::size_t>(m.second)];
      a.emplace_back(static_cast<float>(x.x()), static_cast<float>(x.y()));
      b.emplace_back(static_cast<float>(y.x()), static_cast<float>(y.y()));
    }
    cv::theRNG().state = o_.seed + static_cast<unsigned>(c) + 1u;
    if (homographyExplains(homographyInliers(a, b, verify_px), a.size(), o_.init)) {
      ++planar;  // refused whatever its essential matrix: not counted as tried
      continue;
    }
    ++tried;
    const TwoViewResult tv = verifyTwoView(a, b, rec_.K, verify_px, o_.seed, true);
    // Why the first candidate (the most matches) failed: what the failure says. A pair refused
    // whose rays meet at less than min_angle_deg or init_min_parallax_deg (the median of its
    // inliers) lacked baseline, as a video's near frames do: not counted as tried either.
    const double parallax = medianParallaxDeg(tv, a, b, rec_.K);
    auto refused = [&](const std::string& why) {
      if (first_reason.empty()) first_reason = "images " + std::to_string(p.a) + " and " + std::to_string(p.b) + ": " + why;
      if (lacksBaseline(tv, parallax, narrow_deg)) {
        --tried;
        ++narrow;
      }
    };
    const std::string why = initialPairRejection(tv, parallax, o_.init);
    if (!why.empty()) {
      refused(why);
      continue;
    }
    rec_.cam_from_world[static_cast<std::size_t>(p.a)] = CameraPose();
    rec_.cam_from_world[static_cast<std::size_t>(p.b)] = tv.second_from_first;
    rec_.registered[static_cast<std::size_t>(p.a)] = rec_.registered[static_cast<std::size_t>(p.b)] = 1;
    gauge_ = p.b;
    first_ = p.a;
    const int made = triangulateNew(p.b);
    if (made < o_.init.min_points) {
      refused(std::to_string(made) + " points triangulated (fewer than " + std::to_string(o_.init.min_points) + ")");
      resetModel();
      continue;
    }
    rec_.initial_pair = {p.a, p.b};
    rec_.initial_parallax_deg = parallax;
    init_index_ = c;
    globalAdjust();
    rec_.registration_s = {now() - t_init_, now() - t_init_};  // the initial pair
    return "";
  }
  const std::string skipped = std::to_string(planar) + " pairs skipped: a homography explains more than " +
                              optionNumberText(100 * o_.init.max_homography_ratio) + " % of their matches (too little baseline, or a plane); " +
                              std::to_string(narrow) + " more refused, their rays meeting at less than " + optionNumberText(narrow_deg) +
                              " deg (min_angle_deg, or init_min_parallax_deg if larger), not counted";
  if (first_reason.empty())
    return "of the " + std::to_string(candidates.size()) + " pairs with " + std::to_string(o_.init.min_matches) + " verified matches or more, " +
           skipped;
  return first_reason + " (the first of " + std::to_string(tried) + " pairs tried, most matches first; " + skipped + ")";
}

std::string IncrementalMapper::initialiseAtParallax(double parallax_deg) {
  o_.init.min_parallax_deg = parallax_deg;
  std::string why = initialise();
  while (!why.empty() && o_.init.min_parallax_deg > 0) {
    const double half = o_.init.min_parallax_deg / 2;
    o_.init.min_parallax_deg = o_.min_angle_deg > 0 && half >= o_.min_angle_deg ? half : 0;
    ++rec_.parallax_relaxations;
    why = initialise();
  }
  return why;
}

void IncrementalMapper::resetModel() {
  std::fill(rec_.registered.begin(), rec_.registered.end(), 0);
  rec_.initial_pair.clear();
  rec_.registration_s.clear();
  band_sigma_.clear();
  for (auto& tp : track_points_) tp.clear();
  rec_.points.clear();
  rec_.point_obs.clear();
  point_track_.clear();
}

int IncrementalMapper::nextImage(const std::set<int>& rejected) const {
  std::vector<char> has_point(track_points_.size());
  for (std::size_t t = 0; t < track_points_.size(); ++t) has_point[t] = !track_points_[t].empty();
  return chooseNextImage(tracks_, counts_, rec_.registered, has_point, rejected, o_.next_min_correspondences);
}

bool IncrementalMapper::registerImage(int img) {
  std::vector<cv::Point3d> obj;
  std::vector<cv::Point2d> pix;
  std::vector<int> kp_of, point_of;  // per 2D-3D match: keypoint and point (an ambiguous track's keypoint has one per point)
  for (int k = 0; k < static_cast<int>(kps_[static_cast<std::size_t>(img)].size()); ++k) {
    const int t = tracks_.trackOf(img, k);
    if (t < 0) continue;
    for (int pt : track_points_[static_cast<std::size_t>(t)]) {
      const Vec3& X = rec_.points[static_cast<std::size_t>(pt)];
      obj.emplace_back(X.x(), X.y(), X.z());
      const auto& p = kps_[static_cast<std::size_t>(img)][static_cast<std::size_t>(k)];
      pix.emplace_back(p.x(), p.y());
      kp_of.push_back(k);
      point_of.push_back(pt);
    }
  }
  if (static_cast<int>(obj.size()) < o_.min_pnp_inliers) {
    rec_.failure[static_cast<std::size_t>(img)] = "too few 2D-3D matches (" + std::to_string(obj.size()) + ")";
    return false;
  }
  const PnpResult pnp = solvePnpRobust(obj, pix, rec_.K, o_.reproj_px, o_.pnp_iterations, o_.pnp_confidence, o_.min_pnp_inliers,
                                       o_.seed + static_cast<unsigned>(img) * 7919u);
  if (!pnp.ok) {
    rec_.failure[static_cast<std::size_t>(img)] =
        "PnP RANSAC found " + std::to_string(pnp.inliers.size()) + " inliers of " + std::to_string(obj.size()) + " 2D-3D matches";
    return false;
  }
  rec_.cam_from_world[static_cast<std::size_t>(img)] = pnp.cam_from_world;
  rec_.registered[static_cast<std::size_t>(img)] = 1;
  // Attach the image's inlier observations to their points: one keypoint per point and one
  // point per keypoint, the closest first (only an ambiguous track's inliers can compete).
  std::vector<std::tuple<double, int, int>> cand;  // (error, point, keypoint)
  for (int r : pnp.inliers) {
    const int k = kp_of[static_cast<std::size_t>(r)], pt = point_of[static_cast<std::size_t>(r)];
    cand.emplace_back(reprojectionError(pnp.cam_from_world, rec_.K, rec_.points[static_cast<std::size_t>(pt)],
                                        kps_[static_cast<std::size_t>(img)][static_cast<std::size_t>(k)]),
                      pt, k);
  }
  std::stable_sort(cand.begin(), cand.end(), [](const auto& x, const auto& y) { return std::get<0>(x) < std::get<0>(y); });
  std::set<int> used_points, used_kps;
  for (const auto& [e, pt, k] : cand) {
    if (used_points.count(pt) || used_kps.count(k)) continue;
    used_points.insert(pt);
    used_kps.insert(k);
    rec_.point_obs[static_cast<std::size_t>(pt)].push_back({img, k});
  }
  return true;
}

int IncrementalMapper::triangulateTrack(int t, double min_angle_rad) {
  if (tracks_.ambiguous[static_cast<std::size_t>(t)]) return triangulateAmbiguous(t, min_angle_rad);
  if (!track_points_[static_cast<std::size_t>(t)].empty()) return -1;
  std::vector<CameraPose> cams;
  std::vector<Eigen::Vector2d> px;
  std::vector<std::pair<int, int>> obs;
  for (const auto& ob : tracks_.tracks[static_cast<std::size_t>(t)]) {
    if (!rec_.registered[static_cast<std::size_t>(ob.first)]) continue;
    cams.push_back(rec_.cam_from_world[static_cast<std::size_t>(ob.first)]);
    px.push_back(kps_[static_cast<std::size_t>(ob.first)][static_cast<std::size_t>(ob.second)]);
    obs.push_back(ob);
  }
  const std::optional<TrackPoint> point = triangulateTrackPoint(cams, px, rec_.K, min_angle_rad, o_.reproj_px);
  if (!point) return -1;
  std::vector<std::pair<int, int>> good;
  for (std::size_t i : point->kept) good.push_back(obs[i]);
  return addPoint(t, point->X, std::move(good));
}

int IncrementalMapper::addPoint(int t, const Vec3& X, std::vector<std::pair<int, int>> obs) {
  const int p = static_cast<int>(rec_.points.size());
  rec_.points.push_back(X);
  rec_.point_obs.push_back(std::move(obs));
  point_track_.push_back(t);
  track_points_[static_cast<std::size_t>(t)].push_back(p);
  return p;
}

std::set<std::pair<int, int>> IncrementalMapper::usedFeatures(int t) const {
  std::set<std::pair<int, int>> used;
  for (int p : track_points_[static_cast<std::size_t>(t)])
    for (const auto& ob : rec_.point_obs[static_cast<std::size_t>(p)]) used.insert(ob);
  return used;
}

std::vector<std::size_t> IncrementalMapper::closestPerImage(const std::vector<std::pair<int, int>>& cand, const Vec3& X, double& cost) const {
  std::map<int, std::pair<double, std::size_t>> best;  // image -> (error, index in cand)
  for (std::size_t i = 0; i < cand.size(); ++i) {
    const CameraPose& c = rec_.cam_from_world[static_cast<std::size_t>(cand[i].first)];
    if (c.toCamera(X).z() <= 0) continue;
    const double e = reprojectionError(c, rec_.K, X, kps_[static_cast<std::size_t>(cand[i].first)][static_cast<std::size_t>(cand[i].second)]);
    if (e >= o_.reproj_px) continue;
    const auto it = best.find(cand[i].first);
    if (it == best.end() || e < it->second.first) best[cand[i].first] = {e, i};
  }
  std::vector<std::size_t> in;
  cost = 0;
  for (const auto& [img, b] : best) {
    in.push_back(b.second);
    cost += b.first;
  }
  return in;
}

int IncrementalMapper::triangulateAmbiguous(int t, double min_angle_rad) {
  const std::set<std::pair<int, int>> used = usedFeatures(t);
  std::vector<std::pair<int, int>> cand;
  std::set<int> imgs;
  for (const auto& ob : tracks_.tracks[static_cast<std::size_t>(t)])
    if (rec_.registered[static_cast<std::size_t>(ob.first)] && !used.count(ob)) {
      cand.push_back(ob);
      imgs.insert(ob.first);
    }
  if (imgs.size() < 2) return -1;
  std::vector<std::pair<std::size_t, std::size_t>> hyp;
  for (std::size_t i = 0; i < cand.size(); ++i)
    for (std::size_t j = i + 1; j < cand.size(); ++j)
      if (cand[i].first != cand[j].first) hyp.emplace_back(i, j);
  if (hyp.size() > static_cast<std::size_t>(o_.ambiguous_hypotheses)) {
    std::mt19937 rng(o_.seed * 2654435761u + static_cast<unsigned>(t));
    std::shuffle(hyp.begin(), hyp.end(), rng);
    hyp.resize(static_cast<std::size_t>(o_.ambiguous_hypotheses));
  }
  auto pixel = [&](const std::pair<int, int>& ob) { return kps_[static_cast<std::size_t>(ob.first)][static_cast<std::size_t>(ob.second)]; };
  auto pose = [&](const std::pair<int, int>& ob) { return rec_.cam_from_world[static_cast<std::size_t>(ob.first)]; };
  std::vector<std::size_t> best;
  double best_cost = 0;
  for (const auto& [i, j] : hyp) {
    Vec3 X;
    if (!triangulateDlt({pose(cand[i]), pose(cand[j])}, {pixel(cand[i]), pixel(cand[j])}, rec_.K, X)) continue;
    if (triangulationAngle({pose(cand[i]).centre(), pose(cand[j]).centre()}, X) < min_angle_rad) continue;
    double cost = 0;
    std::vector<std::size_t> in = closestPerImage(cand, X, cost);
    if (in.size() > best.size() || (in.size() == best.size() && cost < best_cost)) {
      best = std::move(in);
      best_cost = cost;
    }
  }
  if (best.size() < 2) return -1;
  std::vector<CameraPose> poses;
  std::vector<Eigen::Vector2d> px;
  std::vector<Vec3> centres;
  for (std::size_t i : best) {
    poses.push_back(pose(cand[i]));
    px.push_back(pixel(cand[i]));
    centres.push_back(poses.back().centre());
  }
  Vec3 X;
  if (!triangulateDlt(poses, px, rec_.K, X) || triangulationAngle(centres, X) < min_angle_rad) return -1;
  double cost = 0;
  std::vector<std::pair<int, int>> good;
  for (std::size_t i : closestPerImage(cand, X, cost)) good.push_back(cand[i]);
  if (good.size() < 2) return -1;
  ++rec_.resolved_points;
  return addPoint(t, X, std::move(good));
}

int IncrementalMapper::triangulateNew(int img) {
  int made = 0;
  const double angle = o_.min_angle_deg * M_PI / 180.0;
  for (int k = 0; k < static_cast<int>(kps_[static_cast<std::size_t>(img)].size()); ++k) {
    const int t = tracks_.trackOf(img, k);
    if (t < 0 || !needsPoint(t)) continue;
    if (triangulateTrack(t, angle) >= 0) ++made;
  }
  return made;
}

void IncrementalMapper::adjust(const std::vector<char>& free_cams, int max_iterations) {
  const double t0 = now();
  std::vector<BaObservation> obs;
  std::vector<char> cam_used(rec_.cam_from_world.size(), 0);
  for (std::size_t p = 0; p < rec_.points.size(); ++p) {
    if (rec_.point_obs[p].empty()) continue;
    bool touches = false;
    for (const auto& ob : rec_.point_obs[p]) touches = touches || free_cams[static_cast<std::size_t>(ob.first)];
    if (!touches) continue;
    for (const auto& ob : rec_.point_obs[p]) {
      const double sigma = sigmaOf(ob.first, ob.second);
      obs.push_back({ob.first, static_cast<int>(p), kps_[static_cast<std::size_t>(ob.first)][static_cast<std::size_t>(ob.second)], sigma});
      cam_used[static_cast<std::size_t>(ob.first)] = 1;
    }
  }
  BaOptions bo;
  bo.fixed_cameras.assign(rec_.cam_from_world.size(), 1);
  for (std::size_t i = 0; i < rec_.cam_from_world.size(); ++i) bo.fixed_cameras[i] = !(free_cams[i] && rec_.registered[i]);
  bo.fixed_cameras[static_cast<std::size_t>(first_)] = 1;
  bo.gauge_camera = gauge_;
  bo.refine_intrinsics = o_.refine_intrinsics && std::count(free_cams.begin(), free_cams.end(), 1) > 3;
  bo.threads = o_.threads;
  bo.huber_px = o_.huber_px;
  bo.max_iterations = max_iterations;
  bundleAdjust(rec_.cam_from_world, rec_.points, obs, rec_.K, bo);
  filterOutliers();
  rec_.ba_s += now() - t0;
}

void IncrementalMapper::localAdjust(int img) {
  // The new image and the registered images that share the most points with it.
  std::map<int, int> shared;
  for (std::size_t p = 0; p < rec_.points.size(); ++p) {
    bool has = false;
    for (const auto& ob : rec_.point_obs[p]) has = has || ob.first == img;
    if (!has) continue;
    for (const auto& ob : rec_.point_obs[p])
      if (ob.first != img) ++shared[ob.first];
  }
  std::vector<std::pair<int, int>> order;
  for (const auto& [i, n] : shared) order.emplace_back(n, i);
  std::sort(order.rbegin(), order.rend());
  std::vector<char> free_cams(rec_.cam_from_world.size(), 0);
  free_cams[static_cast<std::size_t>(img)] = 1;
  for (int k = 0; k < o_.local_ba_neighbours && k < static_cast<int>(order.size()); ++k)
    free_cams[static_cast<std::size_t>(order[static_cast<std::size_t>(k)].second)] = 1;
  adjust(free_cams, o_.local_ba_iterations);
}

double IncrementalMapper::sigmaOf(int img, int kp) const {
  if (scales_.empty()) return 1.0;
  const float s = scales_[static_cast<std::size_t>(img)][static_cast<std::size_t>(kp)];
  if (!band_sigma_.empty()) return band_sigma_[static_cast<std::size_t>(bandOf(s))];
  return o_.scale_weighting ? std::max(1.0, s / 1.2) : 1.0;
}

void IncrementalMapper::measureScaleNoise() {
  constexpr std::size_t kMinBand = 50;
  std::vector<std::vector<double>> err(kBands);
  std::vector<double> all;
  for (std::size_t p = 0; p < rec_.points.size(); ++p)
    for (const auto& ob : rec_.point_obs[p]) {
      const double e = reprojectionError(rec_.cam_from_world[static_cast<std::size_t>(ob.first)], rec_.K, rec_.points[p],
                                         kps_[static_cast<std::size_t>(ob.first)][static_cast<std::size_t>(ob.second)]);
      err[static_cast<std::size_t>(bandOf(scales_[static_cast<std::size_t>(ob.first)][static_cast<std::size_t>(ob.second)]))].push_back(e);
      all.push_back(e);
    }
  if (all.size() < 2 * kMinBand) return;
  const double pooled = percentile(std::move(all), 50);
  if (!(pooled > 0)) return;
  constexpr double kMinSigma = 0.25;  // no band weighs more than 16 times the typical observation
  band_sigma_.assign(kBands, 0.0);
  for (std::size_t b = 0; b < err.size(); ++b)
    if (err[b].size() >= kMinBand) band_sigma_[b] = std::max(kMinSigma, percentile(std::move(err[b]), 50) / pooled);
  // A band with too few observations takes the nearest measured one below it (or above).
  for (std::size_t b = 1; b < band_sigma_.size(); ++b)
    if (band_sigma_[b] == 0) band_sigma_[b] = band_sigma_[b - 1];
  for (std::size_t b = band_sigma_.size() - 1; b-- > 0;)
    if (band_sigma_[b] == 0) band_sigma_[b] = band_sigma_[b + 1];
  if (band_sigma_.front() == 0) band_sigma_.assign(kBands, 1.0);  // none measured
  rec_.scale_band_sigma = band_sigma_;
}

void IncrementalMapper::globalAdjust() {
  std::vector<char> free_cams(rec_.registered.begin(), rec_.registered.end());
  adjust(free_cams, o_.global_ba_iterations);
  if (o_.measure_scale_noise && !scales_.empty()) measureScaleNoise();
  ++rec_.global_bas;
  // Re-triangulation of the tracks that failed before the cameras were adjusted.
  const double angle = o_.min_angle_deg * M_PI / 180.0;
  for (std::size_t t = 0; t < tracks_.tracks.size(); ++t)
    while (needsPoint(static_cast<int>(t)) && triangulateTrack(static_cast<int>(t), angle) >= 0) ++rec_.retriangulated;
  if (o_.complete_tracks) completeTracks();
  if (o_.continue_tracks) continueTracks();
}

void IncrementalMapper::continueTracks() {
  const double r = filter_px_;
  if (grid_.empty()) {
    grid_.resize(kps_.size());
    for (std::size_t i = 0; i < kps_.size(); ++i)
      for (int k = 0; k < static_cast<int>(kps_[i].size()); ++k)
        if (tracks_.trackOf(static_cast<int>(i), k) < 0) grid_[i][cellOf(kps_[i][static_cast<std::size_t>(k)])].push_back(k);
  }
  std::vector<char> used(static_cast<std::size_t>(tracks_.features()), 0);
  for (const auto& obs : rec_.point_obs)
    for (const auto& ob : obs) used[static_cast<std::size_t>(tracks_.featureId(ob.first, ob.second))] = 1;
  const long cell = static_cast<long>(std::ceil(r / kCell));
  for (std::size_t p = 0; p < rec_.points.size(); ++p) {
    auto& obs = rec_.point_obs[p];
    if (obs.empty()) continue;
    std::set<int> have;
    for (const auto& ob : obs) have.insert(ob.first);
    std::vector<std::pair<int, int>> added;
    for (std::size_t img = 0; img < kps_.size(); ++img) {
      if (!rec_.registered[img] || have.count(static_cast<int>(img))) continue;
      const CameraPose& c = rec_.cam_from_world[img];
      const Vec3 pc = c.toCamera(rec_.points[p]);
      if (pc.z() <= 0) continue;
      const Eigen::Vector2d x = rec_.K.project(pc);
      const std::pair<long, long> at = cellOf(x);
      TwoNearest two;
      for (long cy = at.second - cell; cy <= at.second + cell; ++cy)
        for (long cx = at.first - cell; cx <= at.first + cell; ++cx) {
          const auto it = grid_[img].find({cx, cy});
          if (it == grid_[img].end()) continue;
          for (int k : it->second) {
            if (used[static_cast<std::size_t>(tracks_.featureId(static_cast<int>(img), k))] ||
                (kps_[img][static_cast<std::size_t>(k)] - x).norm() >= r)
              continue;
            double d = std::numeric_limits<double>::infinity();
            for (const auto& ob : obs)
              d = std::min(d, cv::norm(desc_[img].row(k), desc_[static_cast<std::size_t>(ob.first)].row(ob.second), cv::NORM_L2));
            two.offer(d, k);
          }
        }
      if (two.index < 0 || two.nearest > o_.continue_max_distance || two.nearest > o_.continue_ratio * two.second) continue;
      added.push_back({static_cast<int>(img), two.index});
      used[static_cast<std::size_t>(tracks_.featureId(static_cast<int>(img), two.index))] = 1;
    }
    for (const auto& ob : added) obs.push_back(ob);
    rec_.continued += static_cast<int>(added.size());
  }
}

std::pair<long, long> IncrementalMapper::cellOf(const Eigen::Vector2d& x) {
  return {static_cast<long>(std::floor(x.x() / kCell)), static_cast<long>(std::floor(x.y() / kCell))};
}

void IncrementalMapper::completeTracks() {
  for (std::size_t p = 0; p < rec_.points.size(); ++p) {
    auto& obs = rec_.point_obs[p];
    if (obs.empty()) continue;
    std::set<int> have;
    for (const auto& ob : obs) have.insert(ob.first);
    const int t = point_track_[p];
    const std::set<std::pair<int, int>> used = tracks_.ambiguous[static_cast<std::size_t>(t)] ? usedFeatures(t) : std::set<std::pair<int, int>>();
    std::map<int, std::pair<double, int>> best;  // image -> (error, keypoint)
    for (const auto& el : tracks_.tracks[static_cast<std::size_t>(t)]) {
      if (!rec_.registered[static_cast<std::size_t>(el.first)] || have.count(el.first) || used.count(el)) continue;
      const double e = reprojectionError(rec_.cam_from_world[static_cast<std::size_t>(el.first)], rec_.K, rec_.points[p],
                                         kps_[static_cast<std::size_t>(el.first)][static_cast<std::size_t>(el.second)]);
      if (e >= filter_px_) continue;
      const auto it = best.find(el.first);
      if (it == best.end() || e < it->second.first) best[el.first] = {e, el.second};
    }
    for (const auto& [img, b] : best) {
      obs.push_back({img, b.second});
      ++rec_.completed;
    }
  }
}

void IncrementalMapper::filterOutliers() {
  std::vector<CameraPose> cams;  // per point, reused: this runs after every adjustment
  std::vector<Eigen::Vector2d> px;
  for (std::size_t p = 0; p < rec_.points.size(); ++p) {
    auto& obs = rec_.point_obs[p];
    if (obs.empty()) continue;
    cams.clear();
    px.clear();
    for (const auto& ob : obs) {
      cams.push_back(rec_.cam_from_world[static_cast<std::size_t>(ob.first)]);
      px.push_back(kps_[static_cast<std::size_t>(ob.first)][static_cast<std::size_t>(ob.second)]);
    }
    std::vector<std::pair<int, int>> keep;
    for (std::size_t i : observationsToKeep(rec_.points[p], cams, px, rec_.K, filter_px_, 0.5 * o_.min_angle_deg * M_PI / 180.0))
      keep.push_back(obs[i]);
    if (keep.empty()) {  // the point is dropped; its track may be triangulated again later
      auto& tp = track_points_[static_cast<std::size_t>(point_track_[p])];
      tp.erase(std::remove(tp.begin(), tp.end(), static_cast<int>(p)), tp.end());
    }
    obs = std::move(keep);
  }
}

void IncrementalMapper::compact() {
  std::vector<Vec3> pts;
  std::vector<std::vector<std::pair<int, int>>> obs;
  for (std::size_t p = 0; p < rec_.points.size(); ++p)
    if (rec_.point_obs[p].size() >= 2) {
      pts.push_back(rec_.points[p]);
      obs.push_back(rec_.point_obs[p]);
      rec_.observations += static_cast<long>(rec_.point_obs[p].size());
      for (const auto& el : tracks_.tracks[static_cast<std::size_t>(point_track_[p])])
        rec_.track_features += rec_.registered[static_cast<std::size_t>(el.first)];
    }
  rec_.points = std::move(pts);
  rec_.point_obs = std::move(obs);
}

Reconstruction reconstructIncremental(const std::vector<std::vector<Eigen::Vector2d>>& keypoints, const std::vector<VerifiedPair>& pairs,
                                      const Intrinsics& K, const IncrementalOptions& o, const std::vector<std::vector<float>>& scales,
                                      const std::vector<cv::Mat>& descriptors) {
  o.validate();
  if (o.continue_tracks && descriptors.size() != keypoints.size())
    throw std::invalid_argument("continue_tracks needs the descriptors of every image (" + std::to_string(descriptors.size()) + " for " +
                                std::to_string(keypoints.size()) + " images)");
  IncrementalMapper m(keypoints, pairs, K, o, scales, descriptors);
  return m.run();
}

}  // namespace bench
