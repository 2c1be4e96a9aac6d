#pragma once
// The incremental mapper as a class whose steps can be called one by one (tests/test_mapper.cc
// does): start from an initial pair, choose the next image, register it, triangulate its new
// tracks, adjust, filter. run() is the schedule reconstructIncremental() follows: after each
// registration a local adjustment, a global one every global_ba_every images once the model has
// grown by global_ba_growth since the last (IncrementalOptions::globalAdjustmentDue), an image that
// failed to register retried after the model next changes, a model of the initial pair alone dropped
// for the next pair's, and the final refinement. The
// model in progress is model(). Numerics only (src/sfm/incremental.h has the options).
#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "src/sfm/incremental.h"

namespace bench {

class IncrementalMapper {
 public:
  // The keypoints and the pairs are held by reference and must outlive the mapper (the scales
  // and the descriptors are copied); the tracks are built here.
  IncrementalMapper(const std::vector<std::vector<Eigen::Vector2d>>& kps, const std::vector<VerifiedPair>& pairs, const Intrinsics& K,
                    const IncrementalOptions& o, const std::vector<std::vector<float>>& scales, const std::vector<cv::Mat>& descriptors);

  // The whole schedule; the model at its end, compacted (points of two or more observations).
  Reconstruction run();

  // The steps. Starts the model from the first candidate pair that has baseline
  // (src/sfm/initial_pair.h; its thresholds as given, run() relaxes them): "" when it did, else
  // why the candidate with the most matches could not.
  std::string initialise();
  // initialise() asking `parallax_deg` of the pair, then, while none has it, half of it as long as
  // that is at least min_angle_deg, then nothing: a pair with parallax is preferred, and a scene
  // without one (a slow video's nearest frames) starts as it would without the rule.
  std::string initialiseAtParallax(double parallax_deg);
  // The unregistered image, not in `rejected`, that sees the most triangulated tracks (at least
  // next_min_correspondences); -1 when there is none.
  int nextImage(const std::set<int>& rejected) const;
  // PnP RANSAC on the image's 2D-3D matches through the tracks; its inliers become
  // observations. False (and the image's failure says why) when it does not register.
  bool registerImage(int img);
  // Triangulates the tracks the registered image `img` makes triangulable; the points made.
  int triangulateNew(int img);
  // The image and its local_ba_neighbours most connected images adjusted, the rest held.
  void localAdjust(int img);
  // Every registered camera and point adjusted; then failed tracks triangulated again.
  void globalAdjust();
  // Observations that reproject beyond the outlier threshold (or at too small an angle) removed.
  void filterOutliers();
  // Track completion: observations of a point's track that are not (or no longer) part of the
  // point — rejected by a PnP RANSAC or an earlier outlier filter while the cameras were less
  // accurate — are added back when they reproject within the current threshold (one per image:
  // the closest). More observations per point, fewer decided by one RANSAC draw.
  void completeTracks();
  // continue_tracks: see IncrementalOptions. Candidates come from a grid of each image's
  // keypoints (cells of the search radius), only keypoints in no track (never matched).
  void continueTracks();
  // The threshold filterOutliers, completeTracks and continueTracks use: reproj_px until run()'s
  // final refinement sets final_reproj_px.
  void setOutlierThreshold(double px) { filter_px_ = px; }

  const Reconstruction& model() const { return rec_; }
  const FeatureTracks& tracks() const { return tracks_; }

 private:
  void resetModel();
  // The initial pair (initialiseAtParallax, its thresholds relaxed as run() describes) from the
  // options asked: "" when a pair started the model, else why none could.
  std::string start();
  // Registration until no image is left that can be: each followed by triangulation, a local
  // adjustment and, when due, a global one.
  void grow(double t0);
  // Whether track t may give a(nother) point: one without a point yet, or an ambiguous one.
  bool needsPoint(int t) const { return tracks_.ambiguous[static_cast<std::size_t>(t)] || track_points_[static_cast<std::size_t>(t)].empty(); }
  // Tries to triangulate one track from its registered observations; returns the point index.
  int triangulateTrack(int t, double min_angle_rad);
  int addPoint(int t, const Vec3& X, std::vector<std::pair<int, int>> obs);
  // The features of track t that one of its points holds.
  std::set<std::pair<int, int>> usedFeatures(int t) const;
  // For each image, the observation of `cand` closest to X within the threshold, in front of the
  // camera; the sum of their errors in `cost`.
  std::vector<std::size_t> closestPerImage(const std::vector<std::pair<int, int>>& cand, const Vec3& X, double& cost) const;
  // A point of an ambiguous track (resolve_ambiguous): among the track's registered features
  // that no point of it holds, the largest set, one per image, that one 3D point explains. Two-
  // view hypotheses (every pair of a small set, 64 drawn pairs of a larger one), the best by
  // inliers then by error, refined by DLT on its inliers.
  int triangulateAmbiguous(int t, double min_angle_rad);
  void adjust(const std::vector<char>& free_cams, int max_iterations);
  // An observation's expected localisation error: its scale band's measured noise
  // (measure_scale_noise, once measured), proportional to its scale (scale_weighting), or 1 px.
  double sigmaOf(int img, int kp) const;
  static constexpr int kBands = 8;  // half octaves of keypoint scale above 1.2 (the last: all beyond)
  static int bandOf(float scale) { return std::clamp(static_cast<int>(std::floor(2 * std::log2(std::max(1.0f, scale / 1.2f)))), 0, kBands - 1); }
  // measure_scale_noise: each scale band's median reprojection error over the points' observations
  // now, relative to all observations' (at least a quarter of it).
  void measureScaleNoise();
  static constexpr double kCell = 8.0;  // px
  static std::pair<long, long> cellOf(const Eigen::Vector2d& x);
  void compact();
  static constexpr int kInitRelaxations = 2;  // 60 / 50 / 30 -> 30 / 25 / 15 -> 15 / 15 / 15
  static constexpr int kInitFloor = 15;       // matches, inliers and points: fewer hardly determine a pair
  static constexpr int kModelRestarts = 10;   // initial pairs dropped for a model of two images, at most (each costs its adjustment)

  const std::vector<std::vector<Eigen::Vector2d>>& kps_;
  const std::vector<VerifiedPair>& pairs_;
  IncrementalOptions o_;
  const std::vector<std::vector<float>> scales_;  // copies: the optional inputs are often {} (cv::Mat shares its data)
  const std::vector<cv::Mat> desc_;
  std::vector<double> band_sigma_;                                       // measure_scale_noise: per scale band, once measured
  std::vector<std::map<std::pair<long, long>, std::vector<int>>> grid_;  // per image: cell -> keypoints in no track (continue_tracks)
  Reconstruction rec_;
  std::vector<int> counts_;  // keypoints per image
  FeatureTracks tracks_;
  std::vector<int> point_track_;
  std::vector<std::vector<int>> track_points_;  // per track: its points (at most one unless ambiguous)
  int gauge_ = -1, first_ = 0;
  InitialPairOptions asked_init_;      // o.init as given: start() relaxes o_.init from it each time
  std::size_t init_index_ = 0;         // the pair (index into pairs_) that started the model
  std::set<std::size_t> spent_pairs_;  // initial pairs whose model registered no third image
  double filter_px_ = 0;
  double t_init_ = 0;
};

}  // namespace bench
