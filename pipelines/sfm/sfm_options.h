#pragma once
// The sfm pipeline's options (the detector's, the matching's, the mapper's), its defaults (the
// measured best) and requirements: light, for config checks and planning (the pipeline itself:
// sfm_pipeline.h).
#include <string>

#include "pipelines/pipeline_config.h"
#include "src/features/feature_options.h"
#include "src/sfm/incremental_options.h"

namespace bench {

struct SfmOptions {
  // surf (the baseline's own), sift (OpenCV's), or colmap (COLMAP's SIFT, matching and
  // verification): experiments that tell the features' and the front end's share of the error
  // from the mapper's; the mapper and its options are the same for all.
  std::string detector = "surf";
  bool root_sift = false;  // detector sift: RootSIFT descriptors
  // bench (this incremental mapper) or colmap (COLMAP's, on a database of this front end's
  // keypoints and verified matches): the other half of that experiment.
  std::string mapper = "bench";
  SurfOptions surf;
  MatchOptions match;
  std::string pairs = "auto";       // auto | exhaustive | sequential
  int window = 10;                  // sequential: neighbours matched
  int retrieval = 0;                // sequential: extra pairs by descriptor statistics
  int exhaustive_max = 40;          // auto: exhaustive up to this many images
  double verify_px = 1.0;           // MSAC inlier threshold of the essential matrix (pixels)
  int min_inliers = 30;             // a pair with fewer verified matches is dropped
  bool guided_matching = false;     // after verification, match again along the pair's epipolar lines
  double guided_min_ratio = 0.25;   // ... only for a pair whose geometry explains this share of its ratio-test matches
  bool guided_skip_planar = false;  // ... and not for a pair a homography explains (too little baseline for its lines)
  bool refine_keypoints = false;    // align each track's keypoints by their pixels before mapping
  PatchRefineOptions refine;        // how (its extent, correlation and shift limits)
  IncrementalOptions mapping;

  static SfmOptions defaults();  // the pipeline's own (the detector's threshold and cap differ from SurfOptions')
  static const OptionTable<SfmOptions>& table();
  static SfmOptions parse(Params& p);
};

std::string unmetRequirementOf(const SfmOptions& opts, const Dataset& data);

}  // namespace bench
