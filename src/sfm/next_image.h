#pragma once
// The next image to register: the one with the most 2D-3D correspondences through the tracks
// (features whose track already has a point), as PnP needs them. Numerics only.
#include <set>
#include <vector>

#include "src/sfm/tracks.h"

namespace bench {

// Among the images not `registered` and not in `rejected` (failed since the model last changed),
// the one with the most features whose track has a point (`track_has_point`, per track), when it
// has at least `min_correspondences`; -1 when none has. Ties go to the lower index.
// `keypoints[i]`: the number of features of image i.
int chooseNextImage(const FeatureTracks& tracks, const std::vector<int>& keypoints, const std::vector<char>& registered,
                    const std::vector<char>& track_has_point, const std::set<int>& rejected, int min_correspondences);

}  // namespace bench
