#include "src/features/guided_matching.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace bench {
namespace {

// Keypoints bucketed on a grid, for the ones near a line.
class Grid {
 public:
  Grid(const std::vector<Eigen::Vector2d>& p, double cell) : cell_(cell) {
    if (p.empty()) return;
    lo_ = hi_ = p.front();
    for (const auto& x : p) {
      lo_ = lo_.cwiseMin(x);
      hi_ = hi_.cwiseMax(x);
    }
    nx_ = static_cast<int>((hi_.x() - lo_.x()) / cell_) + 1;
    ny_ = static_cast<int>((hi_.y() - lo_.y()) / cell_) + 1;
    cells_.resize(static_cast<std::size_t>(nx_) * static_cast<std::size_t>(ny_));
    for (std::size_t i = 0; i < p.size(); ++i) cells_[index(p[i])].push_back(static_cast<int>(i));
  }
  // Calls f(k) for every keypoint whose cell the band |l . (x, y, 1)| <= w crosses (a superset).
  template <class F>
  void nearLine(const Eigen::Vector3d& l, double w, F f) const {
    if (cells_.empty()) return;
    const bool by_x = std::abs(l.y()) >= std::abs(l.x());  // the line is flatter than 45 deg: walk the columns
    const int n_major = by_x ? nx_ : ny_, n_minor = by_x ? ny_ : nx_;
    const double a = by_x ? l.x() : l.y(), b = by_x ? l.y() : l.x();
    const double lo_major = by_x ? lo_.x() : lo_.y(), lo_minor = by_x ? lo_.y() : lo_.x();
    for (int c = 0; c < n_major; ++c) {
      // The band's extent on the minor axis over this column: minor = -(a major + l.z +- w) / b.
      const double m0 = lo_major + c * cell_, m1 = m0 + cell_;
      double lo = std::numeric_limits<double>::infinity(), hi = -lo;
      for (double m : {m0, m1})
        for (double s : {-w, w}) {
          const double v = -(a * m + l.z() + s) / b;
          lo = std::min(lo, v);
          hi = std::max(hi, v);
        }
      const int r0 = std::max(0, static_cast<int>(std::floor((lo - lo_minor) / cell_)));
      const int r1 = std::min(n_minor - 1, static_cast<int>(std::floor((hi - lo_minor) / cell_)));
      for (int r = r0; r <= r1; ++r)
        for (int k : cells_[by_x ? at(c, r) : at(r, c)]) f(k);
    }
  }

 private:
  std::size_t at(int x, int y) const { return static_cast<std::size_t>(y) * static_cast<std::size_t>(nx_) + static_cast<std::size_t>(x); }
  std::size_t index(const Eigen::Vector2d& x) const {
    return at(std::min(nx_ - 1, static_cast<int>((x.x() - lo_.x()) / cell_)), std::min(ny_ - 1, static_cast<int>((x.y() - lo_.y()) / cell_)));
  }
  double cell_;
  Eigen::Vector2d lo_ = Eigen::Vector2d::Zero(), hi_ = Eigen::Vector2d::Zero();
  int nx_ = 0, ny_ = 0;
  std::vector<std::vector<int>> cells_;
};

// Each keypoint of `from` matched among those of `to` within max_px of its epipolar line (lines =
// F x for `from` in the first image, F^T x otherwise): the nearest of them if it passes the ratio
// test against the second nearest of them (a lone candidate has none to pass against: no match);
// -1 where none passes.
std::vector<int> bestAlongLines(const SurfFeatures& ff, const std::vector<Eigen::Vector2d>& pf, const SurfFeatures& ft,
                                const std::vector<Eigen::Vector2d>& pt, const Eigen::Matrix3d& F, double max_px, const MatchOptions& o) {
  const Grid grid(pt, std::max(8.0, 4 * max_px));
  std::vector<int> best(pf.size(), -1);
  const int dims = ff.descriptors.cols;
  for (std::size_t i = 0; i < pf.size(); ++i) {
    const Eigen::Vector3d l = F * Eigen::Vector3d(pf[i].x(), pf[i].y(), 1.0);
    const double norm = std::hypot(l.x(), l.y());
    if (!(norm > 0)) continue;
    const Eigen::Vector3d u = l / norm;  // |u . (x, y, 1)|: the distance to the line in pixels
    const float* da = ff.descriptors.ptr<float>(static_cast<int>(i));
    const int lap = ff.keypoints[i].laplacian;
    double d1 = std::numeric_limits<double>::infinity(), d2 = d1;
    int k1 = -1;
    grid.nearLine(u, max_px, [&](int k) {
      if (o.laplacian_gating && ft.keypoints[static_cast<std::size_t>(k)].laplacian != lap) return;
      const double off = std::abs(u.dot(Eigen::Vector3d(pt[static_cast<std::size_t>(k)].x(), pt[static_cast<std::size_t>(k)].y(), 1.0)));
      if (off > max_px) return;
      const float* db = ft.descriptors.ptr<float>(k);
      double s = 0;
      for (int c = 0; c < dims; ++c) s += (da[c] - db[c]) * (da[c] - db[c]);
      const double d = std::sqrt(s);
      if (d < d1) {  // the old nearest becomes the second
        d2 = d1;
        d1 = d;
        k1 = k;
      } else if (d < d2) {
        d2 = d;
      }
    });
    if (k1 >= 0 && d1 < o.ratio * d2) best[i] = k1;
  }
  return best;
}

}  // namespace

std::vector<FeatureMatch> guidedMatches(const SurfFeatures& fa, const std::vector<Eigen::Vector2d>& pa, const SurfFeatures& fb,
                                        const std::vector<Eigen::Vector2d>& pb, const Eigen::Matrix3d& F, double max_px, const MatchOptions& o) {
  std::vector<FeatureMatch> out;
  if (pa.empty() || pb.empty() || fa.descriptors.cols != fb.descriptors.cols) return out;
  const std::vector<int> ab = bestAlongLines(fa, pa, fb, pb, F, max_px, o);
  std::vector<int> ba;
  if (o.mutual) ba = bestAlongLines(fb, pb, fa, pa, F.transpose(), max_px, o);
  for (std::size_t i = 0; i < ab.size(); ++i) {
    const int j = ab[i];
    if (j < 0 || (o.mutual && ba[static_cast<std::size_t>(j)] != static_cast<int>(i))) continue;
    const cv::Mat d = fa.descriptors.row(static_cast<int>(i)) - fb.descriptors.row(j);
    out.push_back({static_cast<int>(i), j, static_cast<float>(cv::norm(d))});
  }
  return out;
}

}  // namespace bench
