#pragma once
// Descriptor matching with FLANN (randomised kd-tree forest, through OpenCV's FLANN module):
// Lowe's ratio test, optional mutual check, and Laplacian-sign gating (a SURF feature only
// matches features of the same blob polarity). And which image pairs to match.
#include <opencv2/core.hpp>
#include <string>
#include <utility>
#include <vector>

#include "src/features/surf.h"

namespace bench {

struct FeatureMatch {
  int a, b;  // keypoint indices in the first and the second image
  float distance;
};

// A kd-tree index over one image's descriptors (one forest per Laplacian sign when gating), or,
// with brute_force, the descriptors themselves searched exhaustively.
class FeatureIndex {
 public:
  FeatureIndex(const SurfFeatures& f, const MatchOptions& o);
  ~FeatureIndex();
  FeatureIndex(const FeatureIndex&) = delete;
  FeatureIndex& operator=(const FeatureIndex&) = delete;
  // Two nearest neighbours (indices into the image's keypoints; -1 when fewer) and distances.
  void knn2(const float* desc, int laplacian, int out_idx[2], float out_dist[2]) const;
  // With brute_force on both sides and the same gating, every pair's distance is computed once
  // (a table per Laplacian sign) and serves the ratio test and the mutual check alike.
  friend std::vector<FeatureMatch> matchFeatures(const SurfFeatures& fa, const FeatureIndex& ia, const SurfFeatures& fb, const FeatureIndex& ib,
                                                 const MatchOptions& o);

 private:
  struct Impl;
  Impl* impl_;
};

std::vector<FeatureMatch> matchFeatures(const SurfFeatures& fa, const FeatureIndex& ia, const SurfFeatures& fb, const FeatureIndex& ib,
                                        const MatchOptions& o);

enum class PairMode { Exhaustive, Sequential };

// Image pairs (i < j) to match: all pairs, or each image with the next `window`; plus, with
// `retrieval` > 0, each image's most similar others by a global descriptor statistic (the mean
// of the absolute descriptor, a vocabulary-free retrieval).
std::vector<std::pair<int, int>> selectPairs(const std::vector<SurfFeatures>& f, PairMode mode, int window, int retrieval);

}  // namespace bench
