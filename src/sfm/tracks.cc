#include "src/sfm/tracks.h"

#include <algorithm>
#include <iterator>
#include <map>
#include <numeric>
#include <set>
#include <unordered_map>
#include <stdexcept>
#include <string>

namespace bench {
namespace {

struct UnionFind {
  std::vector<int> p;
  explicit UnionFind(int n) : p(static_cast<std::size_t>(n)) { std::iota(p.begin(), p.end(), 0); }
  int find(int x) {
    while (p[static_cast<std::size_t>(x)] != x) x = p[static_cast<std::size_t>(x)] = p[static_cast<std::size_t>(p[static_cast<std::size_t>(x)])];
    return x;
  }
  void unite(int a, int b) { p[static_cast<std::size_t>(find(a))] = find(b); }
};

// Whether two ascending image lists have an image in common (without building the intersection).
bool shareAnImage(const std::vector<int>& a, const std::vector<int>& b) {
  for (std::size_t i = 0, j = 0; i < a.size() && j < b.size();) {
    if (a[i] == b[j]) return true;
    a[i] < b[j] ? ++i : ++j;
  }
  return false;
}

}  // namespace

FeatureTracks buildTracks(const std::vector<int>& keypoints, const std::vector<VerifiedPair>& pairs, bool keep_ambiguous, int max_per_image,
                          int min_length) {
  FeatureTracks out;
  const int images = static_cast<int>(keypoints.size());
  out.offset_.assign(keypoints.size() + 1, 0);
  for (std::size_t i = 0; i < keypoints.size(); ++i) out.offset_[i + 1] = out.offset_[i] + keypoints[i];
  auto id = [&](int img, int kp) { return out.offset_[static_cast<std::size_t>(img)] + kp; };
  UnionFind uf(out.offset_.back());
  for (const auto& p : pairs) {
    if (p.a < 0 || p.a >= images || p.b < 0 || p.b >= images || p.a == p.b)
      throw std::invalid_argument("tracks: pair (" + std::to_string(p.a) + ", " + std::to_string(p.b) + ") is not two of the " +
                                  std::to_string(images) + " images");
    for (const auto& m : p.matches) {
      if (m.first < 0 || m.first >= keypoints[static_cast<std::size_t>(p.a)] || m.second < 0 || m.second >= keypoints[static_cast<std::size_t>(p.b)])
        throw std::invalid_argument("tracks: a match of pair (" + std::to_string(p.a) + ", " + std::to_string(p.b) +
                                    ") names a keypoint the image does not have");
    }
    for (std::size_t k = 0; k < p.strongCount(); ++k) uf.unite(id(p.a, p.matches[k].first), id(p.b, p.matches[k].second));
  }
  // The weak links, in pair order: a link joins two components only when they share no image.
  if (std::any_of(pairs.begin(), pairs.end(), [&](const VerifiedPair& p) { return p.strongCount() < p.matches.size(); })) {
    std::unordered_map<int, std::vector<int>> images_of;  // root -> the images of its component, ascending
    images_of.reserve(static_cast<std::size_t>(out.offset_.back()));
    for (int img = 0; img < images; ++img)
      for (int k = 0; k < keypoints[static_cast<std::size_t>(img)]; ++k) {
        std::vector<int>& v = images_of[uf.find(id(img, k))];
        if (v.empty() || v.back() != img) v.push_back(img);
      }
    for (const auto& p : pairs)
      for (std::size_t k = p.strongCount(); k < p.matches.size(); ++k) {
        const int ra = uf.find(id(p.a, p.matches[k].first)), rb = uf.find(id(p.b, p.matches[k].second));
        if (ra == rb) continue;
        std::vector<int>&ia = images_of[ra], &ib = images_of[rb];
        if (shareAnImage(ia, ib)) continue;  // it would put two features of one image into one track
        std::vector<int> merged;
        std::merge(ia.begin(), ia.end(), ib.begin(), ib.end(), std::back_inserter(merged));
        uf.p[static_cast<std::size_t>(ra)] = rb;
        images_of[rb] = std::move(merged);
        images_of.erase(ra);
      }
  }
  // Components in order of their first feature (image, then keypoint).
  std::map<int, int> component_of_root;
  std::vector<std::vector<Feature>> components;
  for (int img = 0; img < images; ++img)
    for (int k = 0; k < keypoints[static_cast<std::size_t>(img)]; ++k) {
      const int r = uf.find(id(img, k));
      const auto it = component_of_root.find(r);
      int c;
      if (it == component_of_root.end()) {
        c = static_cast<int>(components.size());
        component_of_root[r] = c;
        components.emplace_back();
      } else {
        c = it->second;
      }
      components[static_cast<std::size_t>(c)].push_back({img, k});
    }
  // Dropping a whole ambiguous component is measured, not assumed: keeping its strongest-pair-first
  // parts instead gave 60 % more points on the synthetic corridor's repeated texture, 24 % more
  // ATE and twice the adjustment time (neutral on Strecha). A component with many features per
  // image is a chain through repeated texture rather than a few tracks joined by one wrong match:
  // too many hypotheses, little to find in it (max_per_image).
  for (auto& t : components) {
    if (t.size() < static_cast<std::size_t>(std::max(2, min_length))) continue;
    std::set<int> imgs;
    bool one_per_image = true;
    for (const auto& ob : t) one_per_image = imgs.insert(ob.first).second && one_per_image;
    if (!one_per_image) {
      ++out.ambiguous_components;
      if (!keep_ambiguous || imgs.size() < 2 || t.size() > static_cast<std::size_t>(max_per_image) * imgs.size()) continue;
    }
    out.ambiguous.push_back(one_per_image ? 0 : 1);
    out.tracks.push_back(std::move(t));
  }
  out.track_of_.assign(static_cast<std::size_t>(out.offset_.back()), -1);
  for (std::size_t t = 0; t < out.tracks.size(); ++t)
    for (const auto& ob : out.tracks[t]) out.track_of_[static_cast<std::size_t>(id(ob.first, ob.second))] = static_cast<int>(t);
  return out;
}

}  // namespace bench
