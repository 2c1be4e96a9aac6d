#pragma once
// Guided matching (COLMAP's `guided_matching`, Hartley and Zisserman's guided search): once a
// pair's epipolar geometry is verified, each keypoint of the first image is matched only among
// the keypoints of the second that lie within `max_px` of its epipolar line, with the ratio test
// and the mutual check among those candidates. On wide baselines a descriptor's nearest neighbour
// over the whole image is often another part of the object; near the line it is rarely so: the
// ratio test fails on far fewer true matches. Numerics only.
#include <Eigen/Core>
#include <vector>

#include "src/features/matching.h"

namespace bench {

// `pa`, `pb`: the keypoints' positions (pixels, as F takes them: x_b^T F x_a = 0); `F`: the
// pair's fundamental matrix. A match is the nearest descriptor among the keypoints within
// `max_px` of the epipolar line, nearer than `o.ratio` times the second nearest of them (a lone
// candidate: no match), the same both ways when `o.mutual` (so within `max_px` of the line in
// both images), between keypoints of the same Laplacian sign when `o.laplacian_gating`. Sorted
// by the first image's keypoint.
std::vector<FeatureMatch> guidedMatches(const SurfFeatures& fa, const std::vector<Eigen::Vector2d>& pa, const SurfFeatures& fb,
                                        const std::vector<Eigen::Vector2d>& pb, const Eigen::Matrix3d& F, double max_px, const MatchOptions& o);

}  // namespace bench
