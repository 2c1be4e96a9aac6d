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
#include "src/sfm/incremental_options.h"
#include "src/sfm/initial_pair.h"
#include "src/sfm/tracks.h"
#include "src/sfm/two_view.h"
#include "src/util/option_table.h"

namespace bench {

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
  std::vector<int> initial_pair;    // the two images that started the model (empty: none did)
  double initial_parallax_deg = 0;  // the median angle at which its inliers' rays met
  int parallax_relaxations = 0;     // times no pair had the parallax asked for (init_min_parallax_deg halved, then dropped)
  int init_relaxations = 0;         // times the initial pair's thresholds were halved before a pair started the model
  int model_restarts = 0;           // initial pairs dropped because their model registered no third image
  int ambiguous_tracks = 0;         // match components that held two features of one image (dropped unless resolve_ambiguous)
  int resolved_points = 0;          // points made from such components (resolve_ambiguous)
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
