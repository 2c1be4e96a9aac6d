#include "src/features/matching.h"

#include "src/util/option_table.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <opencv2/flann.hpp>
#include <set>
#include <stdexcept>

namespace bench {

struct FeatureIndex::Impl {
  // Per Laplacian sign (index 0: -1, 1: +1), or a single index in slot 0 without gating.
  cv::Mat desc[2];
  std::vector<int> ids[2];
  mutable cv::flann::Index index[2];  // knnSearch is not const in OpenCV but changes nothing
  bool built[2] = {false, false};
  bool gating = true;
  bool brute = false;
  int checks = 64;
  // The index slot a feature of this Laplacian sign is in.
  int slotOf(int laplacian) const { return gating ? (laplacian > 0 ? 1 : 0) : 0; }
  // The two nearest of every row of `queries` in slot's index, in one call: FLANN searches each
  // row as it would alone (the same leaves visited, the same answer), without the per-call setup.
  void search(int slot, const cv::Mat& queries, cv::Mat& idx, cv::Mat& dist) const {
    idx.create(queries.rows, 2, CV_32S);
    dist.create(queries.rows, 2, CV_32F);
    index[slot].knnSearch(queries, idx, dist, 2, cv::flann::SearchParams(checks));
  }
  // Row r of a search's answer as feature ids and L2 distances (-1 where FLANN found none).
  void neighbours(int slot, const cv::Mat& idx, const cv::Mat& dist, int r, int out_idx[2], float out_dist[2]) const {
    for (int k = 0; k < 2; ++k) {
      out_idx[k] = -1;
      out_dist[k] = 0;
      const int j = idx.at<int>(r, k);
      if (j < 0 || j >= static_cast<int>(ids[slot].size())) continue;
      out_idx[k] = ids[slot][static_cast<std::size_t>(j)];
      out_dist[k] = std::sqrt(std::max(0.0f, dist.at<float>(r, k)));  // FLANN returns squared L2
    }
  }
};

FeatureIndex::FeatureIndex(const SurfFeatures& f, const MatchOptions& o) : impl_(new Impl) {
  impl_->gating = o.laplacian_gating;
  impl_->brute = o.brute_force;
  impl_->checks = o.checks;
  for (int i = 0; i < static_cast<int>(f.keypoints.size()); ++i) {
    const int slot = impl_->slotOf(f.keypoints[static_cast<std::size_t>(i)].laplacian);
    impl_->ids[slot].push_back(i);
  }
  for (int s = 0; s < 2; ++s) {
    if (impl_->ids[s].size() < 2) continue;
    impl_->desc[s].create(static_cast<int>(impl_->ids[s].size()), f.descriptors.cols, CV_32F);
    for (std::size_t k = 0; k < impl_->ids[s].size(); ++k) f.descriptors.row(impl_->ids[s][k]).copyTo(impl_->desc[s].row(static_cast<int>(k)));
    if (!o.brute_force) {
      // FLANN's randomised kd-trees draw their split dimensions from cv::theRNG(), a state per
      // thread: trees built in the worker threads of a parallel loop depended on which thread
      // built which index after which, and the matches (and the reconstruction) differed at 1
      // and 2 threads. Each tree is built from the same seed, so it depends on its descriptors
      // only; the thread's own sequence is left as it was.
      const cv::RNG kept = cv::theRNG();
      cv::theRNG() = cv::RNG(0x5eed + static_cast<unsigned>(s));
      impl_->index[s].build(impl_->desc[s], cv::flann::KDTreeIndexParams(o.trees), cvflann::FLANN_DIST_L2);
      cv::theRNG() = kept;
    }
    impl_->built[s] = true;
  }
}

FeatureIndex::~FeatureIndex() { delete impl_; }

void FeatureIndex::knn2(const float* desc, int laplacian, int out_idx[2], float out_dist[2]) const {
  out_idx[0] = out_idx[1] = -1;
  out_dist[0] = out_dist[1] = 0;
  const int slot = impl_->slotOf(laplacian);
  if (!impl_->built[slot]) return;
  cv::Mat q(1, impl_->desc[slot].cols, CV_32F, const_cast<float*>(desc));
  if (impl_->brute) {
    const cv::Mat& D = impl_->desc[slot];
    float best[2] = {std::numeric_limits<float>::max(), std::numeric_limits<float>::max()};
    int bi[2] = {-1, -1};
    for (int r = 0; r < D.rows; ++r) {
      const float d2 = static_cast<float>(cv::normL2Sqr(desc, D.ptr<float>(r), D.cols));
      if (d2 < best[0]) {
        best[1] = best[0];
        bi[1] = bi[0];
        best[0] = d2;
        bi[0] = r;
      } else if (d2 < best[1]) {
        best[1] = d2;
        bi[1] = r;
      }
    }
    for (int k = 0; k < 2; ++k)
      if (bi[k] >= 0) {
        out_idx[k] = impl_->ids[slot][static_cast<std::size_t>(bi[k])];
        out_dist[k] = std::sqrt(best[k]);
      }
    return;
  }
  cv::Mat idx, dist;
  impl_->search(slot, q, idx, dist);
  impl_->neighbours(slot, idx, dist, 0, out_idx, out_dist);
}

namespace {
// Lowe's ratio test on two nearest neighbours (either missing: no match).
bool passesRatio(const int idx[2], const float d[2], double ratio) { return idx[0] >= 0 && idx[1] >= 0 && d[0] < ratio * d[1]; }

void sortByFirstImage(std::vector<FeatureMatch>& m) {
  std::sort(m.begin(), m.end(), [](const FeatureMatch& x, const FeatureMatch& y) { return x.a < y.a; });
}

// Squared L2 distance of every row of A (na x dim) to every row of B (nb x dim), row-major into
// out (na x nb). Eight partial sums a pair, so the compiler vectorises the loop without
// reassociating anything: the AVX2 clone (chosen at load time where the CPU has it) and the
// baseline one give the same floats.
__attribute__((target_clones("avx2", "default"))) void squaredDistances(const float* A, int na, const float* B, int nb, int dim, float* out) {
  for (int i = 0; i < na; ++i) {
    const float* a = A + static_cast<std::ptrdiff_t>(i) * dim;
    for (int j = 0; j < nb; ++j) {
      const float* b = B + static_cast<std::ptrdiff_t>(j) * dim;
      float acc[8] = {0, 0, 0, 0, 0, 0, 0, 0};
      int k = 0;
      for (; k + 8 <= dim; k += 8)
        for (int l = 0; l < 8; ++l) {
          const float d = a[k + l] - b[k + l];
          acc[l] += d * d;
        }
      float s = ((acc[0] + acc[4]) + (acc[1] + acc[5])) + ((acc[2] + acc[6]) + (acc[3] + acc[7]));
      for (; k < dim; ++k) {
        const float d = a[k] - b[k];
        s += d * d;
      }
      out[static_cast<std::ptrdiff_t>(i) * nb + j] = s;
    }
  }
}

}  // namespace

std::vector<FeatureMatch> matchFeatures(const SurfFeatures& fa, const FeatureIndex& ia, const SurfFeatures& fb, const FeatureIndex& ib,
                                        const MatchOptions& o) {
  std::vector<FeatureMatch> out;
  const FeatureIndex::Impl& A = *ia.impl_;
  const FeatureIndex::Impl& B = *ib.impl_;
  if (A.brute && B.brute && A.gating == B.gating) {
    // The same rule as knn2 below: the nearest of a slot with fewer than two entries is none;
    // among equal distances the first row wins.
    std::vector<float> d2;
    for (int s = 0; s < 2; ++s) {
      if (!B.built[s] || (o.mutual && !A.built[s]) || A.ids[s].empty()) continue;
      if (!A.built[s]) {  // a single feature of this sign (no table of its own), no mutual check
        const int i = A.ids[s][0];
        int idx[2];
        float d[2];
        ib.knn2(fa.descriptors.ptr<float>(i), fa.keypoints[static_cast<std::size_t>(i)].laplacian, idx, d);
        if (passesRatio(idx, d, o.ratio)) out.push_back({i, idx[0], d[0]});
        continue;
      }
      const int na = static_cast<int>(A.ids[s].size()), nb = static_cast<int>(B.ids[s].size());
      d2.resize(static_cast<std::size_t>(na) * static_cast<std::size_t>(nb));
      squaredDistances(A.desc[s].ptr<float>(), na, B.desc[s].ptr<float>(), nb, A.desc[s].cols, d2.data());
      for (int i = 0; i < na; ++i) {
        const float* row = &d2[static_cast<std::size_t>(i) * static_cast<std::size_t>(nb)];
        float best[2] = {std::numeric_limits<float>::max(), std::numeric_limits<float>::max()};
        int bj = -1;
        for (int j = 0; j < nb; ++j) {
          if (row[j] < best[0]) {
            best[1] = best[0];
            best[0] = row[j];
            bj = j;
          } else if (row[j] < best[1]) {
            best[1] = row[j];
          }
        }
        const float d0 = std::sqrt(best[0]), d1 = std::sqrt(best[1]);
        if (d0 >= o.ratio * d1) continue;
        if (o.mutual) {
          int back = -1;
          float bd = std::numeric_limits<float>::max();
          for (int k = 0; k < na; ++k) {
            const float v = d2[static_cast<std::size_t>(k) * static_cast<std::size_t>(nb) + static_cast<std::size_t>(bj)];
            if (v < bd) {
              bd = v;
              back = k;
            }
          }
          if (back != i) continue;
        }
        out.push_back({A.ids[s][static_cast<std::size_t>(i)], B.ids[s][static_cast<std::size_t>(bj)], d0});
      }
    }
    sortByFirstImage(out);
    return out;
  }
  const bool batched = !A.brute && !B.brute && A.gating == B.gating;
  if (batched) {
    // Each slot's features of a searched in b's index of the same slot in one call, and the
    // ratio test's survivors searched back in a's in another: the matches of the loop below.
    for (int s = 0; s < 2; ++s) {
      if (!A.built[s] || !B.built[s]) continue;  // fewer than two of a sign on a side: the loop below
      cv::Mat idx, dist;
      B.search(s, A.desc[s], idx, dist);
      std::vector<FeatureMatch> cand;
      for (int r = 0; r < idx.rows; ++r) {
        int j[2];
        float d[2];
        B.neighbours(s, idx, dist, r, j, d);
        if (!passesRatio(j, d, o.ratio)) continue;
        cand.push_back({A.ids[s][static_cast<std::size_t>(r)], j[0], d[0]});
      }
      if (o.mutual && !cand.empty()) {
        cv::Mat back(static_cast<int>(cand.size()), fb.descriptors.cols, CV_32F);
        for (std::size_t k = 0; k < cand.size(); ++k) fb.descriptors.row(cand[k].b).copyTo(back.row(static_cast<int>(k)));
        cv::Mat bidx, bdist;
        A.search(s, back, bidx, bdist);
        std::size_t kept = 0;
        for (std::size_t k = 0; k < cand.size(); ++k) {
          int j[2];
          float d[2];
          A.neighbours(s, bidx, bdist, static_cast<int>(k), j, d);
          if (j[0] == cand[k].a) cand[kept++] = cand[k];
        }
        cand.resize(kept);
      }
      out.insert(out.end(), cand.begin(), cand.end());
    }
  }
  for (int i = 0; i < static_cast<int>(fa.keypoints.size()); ++i) {
    if (batched) {
      const int s = A.slotOf(fa.keypoints[static_cast<std::size_t>(i)].laplacian);
      if (A.built[s] && B.built[s]) continue;  // searched above
    }
    int idx[2];
    float d[2];
    ib.knn2(fa.descriptors.ptr<float>(i), fa.keypoints[static_cast<std::size_t>(i)].laplacian, idx, d);
    if (!passesRatio(idx, d, o.ratio)) continue;
    if (o.mutual) {
      int back[2];
      float bd[2];
      ia.knn2(fb.descriptors.ptr<float>(idx[0]), fb.keypoints[static_cast<std::size_t>(idx[0])].laplacian, back, bd);
      if (back[0] != i) continue;
    }
    out.push_back({i, idx[0], d[0]});
  }
  sortByFirstImage(out);
  return out;
}

std::vector<std::pair<int, int>> selectPairs(const std::vector<SurfFeatures>& f, PairMode mode, int window, int retrieval) {
  const int n = static_cast<int>(f.size());
  std::set<std::pair<int, int>> pairs;
  for (int i = 0; i < n; ++i)
    for (int j = i + 1; j < n; ++j)
      if (mode == PairMode::Exhaustive || j - i <= window) pairs.insert({i, j});
  if (retrieval > 0 && mode == PairMode::Sequential) {
    std::vector<cv::Mat> g(static_cast<std::size_t>(n));
    for (int i = 0; i < n; ++i) {
      cv::Mat a = cv::abs(f[static_cast<std::size_t>(i)].descriptors);
      cv::reduce(a, g[static_cast<std::size_t>(i)], 0, cv::REDUCE_AVG);
      cv::Scalar m = cv::mean(g[static_cast<std::size_t>(i)]);
      g[static_cast<std::size_t>(i)] -= m;
      cv::normalize(g[static_cast<std::size_t>(i)], g[static_cast<std::size_t>(i)]);
    }
    for (int i = 0; i < n; ++i) {
      std::vector<std::pair<double, int>> sim;
      for (int j = 0; j < n; ++j)
        if (std::abs(j - i) > window && !g[static_cast<std::size_t>(i)].empty() && !g[static_cast<std::size_t>(j)].empty())
          sim.emplace_back(g[static_cast<std::size_t>(i)].dot(g[static_cast<std::size_t>(j)]), j);
      std::sort(sim.rbegin(), sim.rend());
      for (int k = 0; k < retrieval && k < static_cast<int>(sim.size()); ++k)
        pairs.insert({std::min(i, sim[static_cast<std::size_t>(k)].second), std::max(i, sim[static_cast<std::size_t>(k)].second)});
    }
  }
  return {pairs.begin(), pairs.end()};
}

}  // namespace bench
