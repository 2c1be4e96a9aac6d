#pragma once
// Incremental reconstruction: feature tracks from verified matches, an initial pair chosen by
// inliers and baseline, triangulation with reprojection and angle checks, registration of each
// next image by PnP RANSAC on 2D-3D matches through the tracks, local and periodic global bundle
// adjustment, re-triangulation of failed tracks after adjustment, and outlier filtering.
// Numerics only: keypoints and verified matches in, cameras and points out.
#include <opencv2/core.hpp>
#include <string>
#include <utility>
#include <vector>

#include "src/sfm/bundle_adjustment.h"
#include "src/sfm/initial_pair.h"
#include "src/sfm/tracks.h"
#include "src/sfm/two_view.h"
#include "src/util/option_table.h"

namespace bench {

struct IncrementalOptions {
  double reproj_px = 4.0;        // triangulation, PnP and filtering threshold
  double final_reproj_px = 2.0;  // the last adjustments filter observations at this threshold
  double min_angle_deg = 1.5;    // triangulation angle of a new point
  int min_track_length = 2;      // tracks of fewer features (in all images) are not triangulated
  int min_pnp_inliers = 20;
  InitialPairOptions init;
  double init_verify_px = 0;         // MSAC threshold of the initial pair's verification (0: a quarter of reproj_px)
  int next_min_correspondences = 6;  // an image is tried when it sees at least this many triangulated tracks
  int pnp_iterations = 1000;         // RANSAC iterations of an image's registration
  double pnp_confidence = 0.999;     // RANSAC confidence of an image's registration
  int global_ba_iterations = 50;     // Levenberg-Marquardt iterations of a global adjustment
  int local_ba_neighbours = 8;
  int local_ba_iterations = 50;  // Levenberg-Marquardt iterations of a local adjustment (global ones: 50)
  int global_ba_every = 5;       // images registered between global adjustments
  double huber_px = 1.0;         // bundle adjustment: the Huber loss's scale (quadratic below it)
  bool refine_intrinsics = false;
  bool scale_weighting = false;  // weight observations by 1 / (keypoint scale / 1.2) in adjustment
  // After each global adjustment, each keypoint scale band's (half octaves) reprojection noise
  // measured from the points' observations, relative to all; later adjustments weight by it
  // (instead of scale_weighting's model).
  bool measure_scale_noise = false;
  bool complete_tracks = false;  // add back track observations that fit the point after each global adjustment (measured neutral on Strecha)
  // Keep a match component that holds two features of one image and find its points by their
  // geometry (the largest subsets, one feature per image, that one 3D point explains) instead of
  // dropping it.
  bool resolve_ambiguous = false;
  int ambiguous_max_per_image = 3;  // a component with more features per image (on average) is dropped all the same
  int ambiguous_hypotheses = 64;    // two-view hypotheses drawn per point of an ambiguous component
  // Track continuation by projection (needs the descriptors): after each global adjustment, each
  // point is looked for in the registered images that have no observation of it — a keypoint
  // within the reprojection threshold of where the point projects, never matched to anything,
  // whose descriptor is the closest there to the point's own (within continue_max_distance, and
  // clearly closer than the next candidate) becomes an observation.
  bool continue_tracks = false;
  double continue_max_distance = 0.3;  // descriptor distance (unit-length descriptors)
  double continue_ratio = 0.8;         // the closest candidate's distance at most this share of the next one's
  int threads = 1;
  unsigned seed = 1;
  // Every option, once (key, range, doc: the sfm pipeline's `params:` include them whole), in
  // src/sfm/incremental_options.cc; validate() is its check (OptionError naming the key).
  static const OptionTable<IncrementalOptions>& table();
  void validate() const;
};

struct Reconstruction {
  std::vector<char> registered;
  std::vector<CameraPose> cam_from_world;  // per image
  std::vector<std::string> failure;        // per image: why it was not registered ("" when it was)
  std::vector<Vec3> points;
  std::vector<std::vector<std::pair<int, int>>> point_obs;  // (image, keypoint) per point
  Intrinsics K{};
  double mapping_s = 0, ba_s = 0;
  std::vector<double> registration_s;  // seconds since mapping began, as each image was registered
  int global_bas = 0, retriangulated = 0, completed = 0;
  int init_relaxations = 0;  // times the initial pair's thresholds were halved before a pair started the model
  int ambiguous_tracks = 0;  // match components that held two features of one image (dropped unless resolve_ambiguous)
  int resolved_points = 0;   // points made from such components (resolve_ambiguous)
  // Of the final points: their observations, and the features of their tracks in registered
  // images (what the observations could have been).
  long observations = 0, track_features = 0;
  int continued = 0;                     // observations added by continue_tracks
  std::vector<double> scale_band_sigma;  // measure_scale_noise: the last measured noise per half octave (empty: not measured)
};

// `keypoints[i]`: pixel positions of image i's features; `scales[i]` (optional, may be empty):
// their detection scales, for scale_weighting; `descriptors[i]` (optional): one CV_32F row per
// keypoint, for continue_tracks.
Reconstruction reconstructIncremental(const std::vector<std::vector<Eigen::Vector2d>>& keypoints, const std::vector<VerifiedPair>& pairs,
                                      const Intrinsics& K, const IncrementalOptions& o, const std::vector<std::vector<float>>& scales = {},
                                      const std::vector<cv::Mat>& descriptors = {});

}  // namespace bench
