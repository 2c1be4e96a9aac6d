#include "src/sfm/initial_pair.h"

#include <algorithm>
#include <numeric>

namespace bench {

std::vector<std::size_t> initialPairCandidates(const std::vector<VerifiedPair>& pairs, const InitialPairOptions& o) {
  std::vector<std::size_t> order(pairs.size());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](std::size_t x, std::size_t y) { return pairs[x].matches.size() > pairs[y].matches.size(); });
  std::vector<std::size_t> out;
  for (std::size_t k = 0; k < order.size() && static_cast<int>(k) < o.candidates; ++k) {
    if (static_cast<int>(pairs[order[k]].matches.size()) < o.min_matches) break;
    out.push_back(order[k]);
  }
  return out;
}

std::string initialPairRejection(const TwoViewResult& tv, const InitialPairOptions& o) {
  if (!tv.ok) return "no essential matrix";
  if (static_cast<int>(tv.inliers.size()) < o.min_inliers)
    return std::to_string(tv.inliers.size()) + " inliers (fewer than " + std::to_string(o.min_inliers) + ")";
  if (tv.homography_inliers > o.max_homography_ratio * static_cast<double>(tv.inliers.size()))
    return "a homography explains " + std::to_string(tv.homography_inliers) + " of the " + std::to_string(tv.inliers.size()) +
           " inliers: too planar, or too little baseline";
  return "";
}

}  // namespace bench
