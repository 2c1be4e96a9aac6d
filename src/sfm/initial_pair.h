#pragma once
// The initial pair of an incremental reconstruction: verified pairs tried by number of matches,
// the first whose two views verify again with baseline (the essential matrix explains clearly
// more matches than a homography) and whose points triangulate. Numerics only.
#include <cstddef>
#include <string>
#include <vector>

#include "src/sfm/tracks.h"
#include "src/sfm/two_view.h"

namespace bench {

struct InitialPairOptions {
  int candidates = 300;               // pairs tried at most, most matches first
  int min_matches = 60;               // pairs with fewer verified matches are not tried
  int min_inliers = 50;               // inliers of the pair's essential matrix, verified again
  double max_homography_ratio = 0.7;  // homography inliers / essential inliers above it: too planar, or too little baseline
  int min_points = 30;                // points the pair must triangulate
};

// Indices into `pairs` in the order they are tried: by matches, most first, at most
// `o.candidates`, none with fewer than `o.min_matches`.
std::vector<std::size_t> initialPairCandidates(const std::vector<VerifiedPair>& pairs, const InitialPairOptions& o);

// Why a candidate's two-view geometry cannot start the model ("" when it can).
std::string initialPairRejection(const TwoViewResult& tv, const InitialPairOptions& o);

}  // namespace bench
