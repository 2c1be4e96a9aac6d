#pragma once
// Feature tracks: the connected components of the verified matches over all images (union-find
// over every feature; a pair's weak links afterwards, each only where it joins no two features of
// one image), each a list of (image, keypoint). A component that holds two features of
// one image has a wrong match somewhere and which one is unknown: it is dropped, or kept and
// flagged ambiguous (its points are then split out by geometry, IncrementalOptions::
// resolve_ambiguous). Numerics only.
#include <algorithm>
#include <utility>
#include <vector>

namespace bench {

struct VerifiedPair {
  int a, b;                                  // image indices
  std::vector<std::pair<int, int>> matches;  // keypoint indices (in a, in b), geometric inliers
  // matches[weak_from..] are weaker links (guided matching's, found along the pair's epipolar
  // lines rather than by the whole-image ratio test): they join two tracks only when the two have
  // no image in common, so they extend tracks but never make one ambiguous.
  std::size_t weak_from = static_cast<std::size_t>(-1);
  // How many of the matches are verified ones (the rest, from weak_from on, are weak links).
  std::size_t strongCount() const { return std::min(weak_from, matches.size()); }
};

using Feature = std::pair<int, int>;  // (image, keypoint)

struct FeatureTracks {
  std::vector<std::vector<Feature>> tracks;  // kept tracks, by first feature in (image, keypoint) order
  std::vector<char> ambiguous;               // per track: two features of one image (kept to be resolved)
  int ambiguous_components = 0;              // components with two features of one image, kept or not
  // The track of a feature, -1 when it is in none (never matched, or its component was dropped).
  int trackOf(int image, int keypoint) const { return track_of_[static_cast<std::size_t>(offset_[static_cast<std::size_t>(image)] + keypoint)]; }
  // Index of a feature among all features (offset of its image + keypoint), for per-feature arrays.
  int featureId(int image, int keypoint) const { return offset_[static_cast<std::size_t>(image)] + keypoint; }
  int features() const { return offset_.back(); }

 private:
  friend FeatureTracks buildTracks(const std::vector<int>&, const std::vector<VerifiedPair>&, bool, int, int);
  std::vector<int> offset_{0}, track_of_;
};

// `keypoints[i]`: the number of features of image i. With `keep_ambiguous`, a component with two
// features of one image is kept (flagged) when it spans at least two images and holds at most
// `max_per_image` features per image on average — more is a chain through repeated texture, not a
// few tracks joined by a wrong match. Components of fewer than `min_length` features (and never of
// one) are not tracks: 3 leaves out what only two images see, as COLMAP's triangulator does
// (tri_ignore_two_view_tracks).
FeatureTracks buildTracks(const std::vector<int>& keypoints, const std::vector<VerifiedPair>& pairs, bool keep_ambiguous, int max_per_image = 3,
                          int min_length = 2);

}  // namespace bench
