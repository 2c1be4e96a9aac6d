#include "src/sfm/next_image.h"

namespace bench {

int chooseNextImage(const FeatureTracks& tracks, const std::vector<int>& keypoints, const std::vector<char>& registered,
                    const std::vector<char>& track_has_point, const std::set<int>& rejected, int min_correspondences) {
  int best = -1, best_n = 0;
  for (int i = 0; i < static_cast<int>(keypoints.size()); ++i) {
    if (registered[static_cast<std::size_t>(i)] || rejected.count(i)) continue;
    int n = 0;
    for (int k = 0; k < keypoints[static_cast<std::size_t>(i)]; ++k) {
      const int t = tracks.trackOf(i, k);
      if (t >= 0 && track_has_point[static_cast<std::size_t>(t)]) ++n;
    }
    if (n > best_n) {
      best_n = n;
      best = i;
    }
  }
  return best_n >= min_correspondences ? best : -1;
}

}  // namespace bench
