#pragma once
// The sfm pipeline's optional step between verification and mapping (refine_keypoints): every
// track's keypoints aligned by their pixels to one reference keypoint of the track
// (src/features/patch_refine.h), so that the observations of a point agree to a fraction of what
// the detector places them to. The tracks are the verified matches' connected components, as the
// mapper forms them; the reference is the track's feature with the most verified matches in it.
#include <opencv2/core.hpp>
#include <cstddef>
#include <optional>
#include <vector>

#include "src/features/patch_refine.h"
#include "src/sfm/tracks.h"

namespace bench {

struct KeypointRefinementStats {
  std::size_t tracks = 0;                          // tracks aligned (components without two features of one image)
  std::size_t features = 0;                        // their features other than the references
  std::size_t aligned = 0;                         // of those, moved to where their patch aligns
  std::optional<double> median_shift_px;           // of the aligned (none when nothing aligned)
  std::size_t why[PatchRefineResult::kWhys] = {};  // by PatchRefineResult::Why
};

// `gray[i]`: image i (8-bit); `keypoints[i]`: its keypoints as detected (image pixels), moved in
// place where they align. Parallel over images; two images' pyramids per thread at a time.
KeypointRefinementStats refineTrackKeypoints(const std::vector<cv::Mat>& gray, std::vector<std::vector<PatchKeypoint>>& keypoints,
                                             const std::vector<VerifiedPair>& verified, const PatchRefineOptions& o, int threads);

}  // namespace bench
