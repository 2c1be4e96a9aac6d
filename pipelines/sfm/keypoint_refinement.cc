#include "pipelines/sfm/keypoint_refinement.h"

#include <algorithm>
#include <cmath>
#include <mutex>

#include "src/core/stats.h"
#include "src/util/parallel.h"

namespace bench {

KeypointRefinementStats refineTrackKeypoints(const std::vector<cv::Mat>& gray, std::vector<std::vector<PatchKeypoint>>& keypoints,
                                             const std::vector<VerifiedPair>& verified, const PatchRefineOptions& o, int threads) {
  constexpr int kLevels = 6;
  KeypointRefinementStats st;
  const std::size_t n = keypoints.size();
  std::vector<int> counts(n);
  for (std::size_t i = 0; i < n; ++i) counts[i] = static_cast<int>(keypoints[i].size());
  const FeatureTracks tracks = buildTracks(counts, verified, false);
  // Each track's reference: the feature with the most verified matches within it (the view most
  // like the others), the finest scale among equals.
  std::vector<int> degree(static_cast<std::size_t>(tracks.features()), 0);
  for (const VerifiedPair& p : verified)
    for (const auto& [a, b] : p.matches) {
      ++degree[static_cast<std::size_t>(tracks.featureId(p.a, a))];
      ++degree[static_cast<std::size_t>(tracks.featureId(p.b, b))];
    }
  std::vector<Feature> reference(tracks.tracks.size());
  std::vector<std::vector<int>> references_in(n);  // per image: the tracks whose reference it holds
  for (std::size_t t = 0; t < tracks.tracks.size(); ++t) {
    const auto& track = tracks.tracks[t];
    Feature best = track.front();
    auto better = [&](const Feature& f, const Feature& g) {
      const int df = degree[static_cast<std::size_t>(tracks.featureId(f.first, f.second))],
                dg = degree[static_cast<std::size_t>(tracks.featureId(g.first, g.second))];
      if (df != dg) return df > dg;
      return keypoints[static_cast<std::size_t>(f.first)][static_cast<std::size_t>(f.second)].scale <
             keypoints[static_cast<std::size_t>(g.first)][static_cast<std::size_t>(g.second)].scale;
    };
    for (const Feature& f : track)
      if (better(f, best)) best = f;
    reference[t] = best;
    references_in[static_cast<std::size_t>(best.first)].push_back(static_cast<int>(t));
  }
  st.tracks = tracks.tracks.size();

  // The references' patches, image by image.
  std::vector<ReferencePatch> patches(tracks.tracks.size());
  parallelForBlocks(n, threads, 1, [&](std::size_t b, std::size_t e) {
    for (std::size_t i = b; i < e; ++i) {
      if (references_in[i].empty()) continue;
      const ImagePyramid pyr = buildImagePyramid(gray[i], kLevels);
      for (int t : references_in[i]) {
        const Feature& f = reference[static_cast<std::size_t>(t)];
        patches[static_cast<std::size_t>(t)] = sampleReference(pyr, keypoints[i][static_cast<std::size_t>(f.second)], o);
      }
    }
  });

  // Every other feature of a track aligned to its reference's patch, image by image (references
  // stay where they were detected).
  std::mutex mu;
  std::vector<double> shifts;
  parallelForBlocks(n, threads, 1, [&](std::size_t b, std::size_t e) {
    for (std::size_t i = b; i < e; ++i) {
      std::vector<std::pair<int, PatchRefineResult>> moved;
      std::size_t tried = 0, why[PatchRefineResult::kWhys] = {};
      const ImagePyramid pyr = buildImagePyramid(gray[i], kLevels);
      for (int k = 0; k < counts[i]; ++k) {
        const int t = tracks.trackOf(static_cast<int>(i), k);
        if (t < 0 || reference[static_cast<std::size_t>(t)] == Feature(static_cast<int>(i), k)) continue;
        ++tried;
        const PatchRefineResult r = refineToPatch(patches[static_cast<std::size_t>(t)], pyr, keypoints[i][static_cast<std::size_t>(k)], o);
        ++why[static_cast<int>(r.why)];
        if (r.ok) moved.emplace_back(k, r);
      }
      std::lock_guard<std::mutex> lock(mu);
      st.features += tried;
      st.aligned += moved.size();
      for (int w = 0; w < PatchRefineResult::kWhys; ++w) st.why[w] += why[w];
      for (const auto& [k, r] : moved) {
        PatchKeypoint& kp = keypoints[i][static_cast<std::size_t>(k)];
        shifts.push_back(std::hypot(r.x - kp.x, r.y - kp.y));
        kp.x = r.x;
        kp.y = r.y;
      }
    }
  });
  if (!shifts.empty()) st.median_shift_px = percentile(std::move(shifts), 50);
  return st;
}

}  // namespace bench
