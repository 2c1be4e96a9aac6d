#pragma once
// The initial pair of an incremental reconstruction: verified pairs tried by number of matches,
// the first whose two views verify again with baseline (the essential matrix explains clearly
// more matches than a homography) and whose points triangulate. Numerics only.
#include <cstddef>
#include <string>
#include <vector>

#include "src/sfm/incremental_options.h"
#include "src/sfm/tracks.h"
#include "src/sfm/two_view.h"

namespace bench {

// Indices into `pairs` in the order they are tried: by matches, most first, none with fewer
// than `o.min_matches`. (The mapper verifies at most `o.candidates` of them again, and skips
// without counting those whose matches a homography explains: see homographyExplains.)
std::vector<std::size_t> initialPairCandidates(const std::vector<VerifiedPair>& pairs, const InitialPairOptions& o);

// Whether a homography explains so many of a pair's `matches` that initialPairRejection would
// refuse the pair whatever its essential matrix (its inliers are some of the matches). In a video
// the pairs with the most matches are the nearest frames, with the least baseline: without
// this, they use up the candidates before a pair with baseline is tried.
inline bool homographyExplains(int homography_inliers, std::size_t matches, const InitialPairOptions& o) {
  return homography_inliers > o.max_homography_ratio * static_cast<double>(matches);
}

// The median angle (degrees) at which the rays of a verified pair's inliers meet: the angle
// between each inlier's ray in the second camera and its first-camera ray turned by the pair's
// rotation. 0 without `ok`.
double medianParallaxDeg(const TwoViewResult& tv, const std::vector<cv::Point2f>& a, const std::vector<cv::Point2f>& b, const Intrinsics& K);
// Whether a pair lacks baseline: its essential matrix puts (almost) no inlier within 50
// baselines, or its inliers' rays meet at a median angle (`parallax_deg`, its medianParallaxDeg)
// below min_angle_deg. The mapper does not count such a pair, refused, against the candidates.
bool lacksBaseline(const TwoViewResult& tv, double parallax_deg, double min_angle_deg);

// Why a candidate's two-view geometry cannot start the model ("" when it can); `parallax_deg`:
// its medianParallaxDeg.
std::string initialPairRejection(const TwoViewResult& tv, double parallax_deg, const InitialPairOptions& o);

}  // namespace bench
