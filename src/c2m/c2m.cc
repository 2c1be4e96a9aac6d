#include "src/c2m/c2m.h"

#include <algorithm>
#include <atomic>
#include <cstdint>
#include <cmath>
#include <future>
#include <optional>
#include <stdexcept>
#include <system_error>

#include "src/core/enum_names.h"
#include "src/util/parallel.h"

namespace bench {

namespace {
const EnumName<C2MSign> kSigns[] = {{C2MSign::PseudoNormal, "pseudonormal"}, {C2MSign::Face, "face"}};
}  // namespace

C2MSign parseC2MSign(const std::string& s) {
  if (const std::optional<C2MSign> v = enumValue(kSigns, s)) return *v;
  throw std::invalid_argument(
      "the sign must be pseudonormal (the side of the surface, right at edges and corners) or face (the nearest "
      "triangle's normal, as CloudCompare), not '" +
      s + "'");
}

const char* toString(C2MSign s) { return enumName(kSigns, s); }

namespace {
// The queries' starts (AabbTree::Start): cubes of about this many typical triangle edges on a side,
// grown by this share of their side.
// (Measured on the benchmark's city block and height field: 1-4 edges and 0.1-0.25 within 5 %.)
constexpr double kStartCube = 2.0;
constexpr double kStartMargin = 0.15;
std::size_t chunkOf(const C2MOptions& o) { return std::max<std::size_t>(o.chunk_points, 1); }
}  // namespace

void C2MOptions::validate() const {
  if (!(max_distance > 0)) throw std::invalid_argument("c2m: max_distance must be positive");
}

namespace {
// The tree on this thread, the pseudo-normals (when asked for) on another meanwhile; `meanwhile`
// on whichever of the two is done first.
AabbTree buildBoth(const std::vector<Eigen::Vector3d>& v, const std::vector<std::array<int, 3>>& t, bool pseudo,
                   std::optional<PseudoNormals>& normals, const std::function<void()>& meanwhile) {
  if (!pseudo && !meanwhile) return AabbTree(v, t);
  std::atomic<bool> claimed{!meanwhile};
  auto claim = [&] {
    if (!claimed.exchange(true)) meanwhile();
  };
  auto helper = [&] {
    if (pseudo) normals.emplace(v, t);
    claim();
  };
  std::future<void> pending;
  try {
    pending = std::async(std::launch::async, helper);
  } catch (const std::system_error&) {  // no thread to be had: one after the other
    helper();
    return AabbTree(v, t);
  }
  std::optional<AabbTree> tree;
  try {
    tree.emplace(v, t);
    claim();
  } catch (...) {
    pending.wait();  // the helper writes into the caller's objects: never leave it running
    throw;
  }
  pending.get();
  return std::move(*tree);
}

// A cloud's points put in Morton (Z-curve) order chunk by chunk, so that consecutive queries are
// near each other and the previous point's triangle bounds the next search. The key: the point's
// cell of a 1024^3 grid of cubes over the whole cloud's box (finer than the queries' coherence
// needs).
class MortonOrder {
 public:
  struct Keyed {
    std::uint32_t key, index;  // index: from the chunk's first point
  };
  explicit MortonOrder(const std::vector<Eigen::Vector3f>& points) : points_(points) {
    for (const auto& p : points)
      if (p.allFinite()) {
        lo_ = lo_.cwiseMin(p);
        hi_ = hi_.cwiseMax(p);
      }
    side_ = std::max((hi_ - lo_).maxCoeff(), 1e-12f);
  }
  // The finite points of [c0, c1), in order.
  const std::vector<Keyed>& sort(std::size_t c0, std::size_t c1) {
    order_.resize(c1 - c0);
    std::size_t valid = 0;
    for (std::size_t i = c0; i < c1; ++i) {
      if (!points_[i].allFinite()) continue;
      const Eigen::Vector3f q = ((points_[i] - lo_) / side_ * 1023.0f).cwiseMax(0.0f).cwiseMin(1023.0f);
      const std::uint32_t key =
          spread(static_cast<std::uint32_t>(q.x())) | spread(static_cast<std::uint32_t>(q.y())) << 1 | spread(static_cast<std::uint32_t>(q.z())) << 2;
      order_[valid++] = {key, static_cast<std::uint32_t>(i - c0)};
    }
    order_.resize(valid);
    // LSD radix sort on the 30-bit keys, 16 bits a pass (faster than a comparison sort here).
    tmp_.resize(valid);
    count_.resize(65537);
    for (int shift = 0; shift < 32; shift += 16) {
      std::fill(count_.begin(), count_.end(), 0);
      for (const Keyed& e : order_) ++count_[((e.key >> shift) & 0xffff) + 1];
      for (std::size_t k = 1; k < count_.size(); ++k) count_[k] += count_[k - 1];
      for (const Keyed& e : order_) tmp_[count_[(e.key >> shift) & 0xffff]++] = e;
      order_.swap(tmp_);
    }
    return order_;
  }
  const std::vector<Keyed>& sorted() const { return order_; }
  // The level whose cubes (2^level cells on a side) come nearest to `side` long.
  int level(double side) const {
    const double cells = side / cellSide();
    if (!(cells > 1)) return 0;
    return std::min(10, static_cast<int>(std::lround(std::log2(cells))));
  }
  // The box of the cube of 2^level cells a key is in.
  void cube(std::uint32_t key, int level, Eigen::Vector3d& lo, Eigen::Vector3d& hi) const {
    const double w = cellSide();
    for (int k = 0; k < 3; ++k) {
      const std::uint32_t c = compact(key >> k) >> level;
      lo[k] = static_cast<double>(lo_[k]) + static_cast<double>(c << level) * w;
      hi[k] = static_cast<double>(lo_[k]) + static_cast<double>((c + 1) << level) * w;
    }
  }

 private:
  static std::uint32_t spread(std::uint32_t x) {  // 10 bits -> every third bit
    x &= 0x3ff;
    x = (x | x << 16) & 0x30000ffu;
    x = (x | x << 8) & 0x300f00fu;
    x = (x | x << 4) & 0x30c30c3u;
    x = (x | x << 2) & 0x9249249u;
    return x;
  }
  static std::uint32_t compact(std::uint32_t x) {  // every third bit -> 10 bits
    x &= 0x9249249u;
    x = (x | x >> 2) & 0x30c30c3u;
    x = (x | x >> 4) & 0x300f00fu;
    x = (x | x >> 8) & 0x30000ffu;
    x = (x | x >> 16) & 0x3ffu;
    return x;
  }
  double cellSide() const { return static_cast<double>(side_) / 1023.0; }
  const std::vector<Eigen::Vector3f>& points_;
  Eigen::Vector3f lo_ = Eigen::Vector3f::Constant(std::numeric_limits<float>::max()), hi_ = -lo_;
  float side_ = 1;
  std::vector<Keyed> order_, tmp_;
  std::vector<std::size_t> count_;
};

// The distances, chunk by chunk (memory beyond the cloud and its distances stays bounded: 16 bytes
// a point of one chunk, however large the cloud). `first_sorted`: the first chunk is in order
// already. The answer does not depend on the order (ties go to the lower triangle index).
std::vector<float> measure(const std::vector<Eigen::Vector3f>& points, const AabbTree& tree, const C2MOptions& o, const PseudoNormals* normals,
                           MortonOrder& morton, bool first_sorted) {
  o.validate();
  if (tree.triangles() == 0) throw std::invalid_argument("c2m: the mesh has no (non-degenerate) triangles");
  const bool pseudo = o.signed_distance && o.sign == C2MSign::PseudoNormal;
  if (pseudo && !normals) throw std::invalid_argument("c2m: signing by pseudo-normals needs the mesh's pseudo-normals");
  std::vector<float> d(points.size(), std::numeric_limits<float>::quiet_NaN());
  const std::size_t chunk = chunkOf(o);
  // Consecutive points share a start in the tree: their Morton cube's, grown by a margin.
  const int level = morton.level(kStartCube * tree.typicalEdge());
  for (std::size_t c0 = 0; c0 < points.size(); c0 += chunk) {
    const std::size_t c1 = std::min(points.size(), c0 + chunk);
    const std::vector<MortonOrder::Keyed>& order = c0 == 0 && first_sorted ? morton.sorted() : morton.sort(c0, c1);
    // Blocks taken as the threads free up: outliers and edges make some regions slower.
    parallelForBlocks(order.size(), o.threads, 4096, [&](std::size_t b, std::size_t e) {
      int hint = -1;
      std::uint32_t cube = ~0u;  // the Morton cube of the points at hand, and its start
      AabbTree::Start start;
      for (std::size_t k = b; k < e; ++k) {
        const std::size_t i = c0 + order[k].index;
        if (order[k].key >> (3 * level) != cube) {
          cube = order[k].key >> (3 * level);
          Eigen::Vector3d lo, hi;
          morton.cube(order[k].key, level, lo, hi);
          const double margin = kStartMargin * (hi - lo).maxCoeff();
          start = tree.start(lo.array() - margin, hi.array() + margin);
        }
        if (k + 16 < e) {  // the points are visited out of input order: fetch ahead
          __builtin_prefetch(&points[c0 + order[k + 16].index]);
          __builtin_prefetch(&d[c0 + order[k + 16].index], 1);
        }
        const Eigen::Vector3d p = points[i].cast<double>();
        const NearestTriangle n = tree.nearest(p, o.max_distance, hint, &start);
        if (n.triangle < 0) continue;
        hint = n.triangle;
        double v = n.distance;
        if (o.signed_distance && (pseudo ? normals->at(n.triangle, n.region) : tree.normal(n.triangle)).dot(p - n.point) < 0) v = -v;
        d[i] = static_cast<float>(v);
      }
    });
    if (o.progress) o.progress(c1, points.size());
  }
  return d;
}
}  // namespace

C2MReference::C2MReference(const std::vector<Eigen::Vector3d>& v, const std::vector<std::array<int, 3>>& t, bool pseudo,
                           const std::function<void()>& meanwhile)
    : tree(buildBoth(v, t, pseudo, normals, meanwhile)) {}

std::vector<float> cloudToMeshDistances(const std::vector<Eigen::Vector3f>& points, const AabbTree& tree, const C2MOptions& o,
                                        const PseudoNormals* normals) {
  MortonOrder morton(points);
  return measure(points, tree, o, normals, morton, false);
}

C2MResult cloudToMesh(const std::vector<Eigen::Vector3f>& points, const std::vector<Eigen::Vector3d>& vertices,
                      const std::vector<std::array<int, 3>>& triangles, const C2MOptions& o) {
  o.validate();
  std::optional<MortonOrder> morton;
  // The first chunk's order by whichever thread is done first with the tree or the pseudo-normals.
  C2MReference ref(vertices, triangles, o.signed_distance && o.sign == C2MSign::PseudoNormal, [&] {
    morton.emplace(points);
    morton->sort(0, std::min(points.size(), chunkOf(o)));
  });
  std::vector<float> d = measure(points, ref.tree, o, ref.normals ? &*ref.normals : nullptr, *morton, true);
  return {std::move(ref), std::move(d)};
}

C2MStats c2mStatistics(const std::vector<float>& distances, const std::vector<double>& thresholds, int bins) {
  C2MStats s;
  s.points = distances.size();
  std::vector<float> a;  // |d|: exact in float, as d is; half the memory of doubles
  a.reserve(distances.size());
  double sum_signed = 0;
  for (float v : distances) {
    if (!std::isfinite(v)) {
      ++s.invalid;
      continue;
    }
    a.push_back(std::abs(v));
    sum_signed += v;
  }
  s.measured = a.size();
  for (double t : thresholds) {
    C2MThresholdStats w;
    w.threshold = t;
    double sum = 0, sum2 = 0;
    for (double v : a)
      if (v <= t) {
        ++w.count;
        sum += v;
        sum2 += v * v;
      }
    w.share = s.points ? static_cast<double>(w.count) / static_cast<double>(s.points) : 0;
    if (w.count) {
      w.mean = sum / static_cast<double>(w.count);
      w.std = std::sqrt(std::max(0.0, sum2 / static_cast<double>(w.count) - w.mean * w.mean));
    }
    s.within.push_back(w);
  }
  if (a.empty()) return s;
  double sum = 0, sum2 = 0;  // in the points' order, before the selection below moves them
  for (double v : a) {
    sum += v;
    sum2 += v * v;
  }
  // The order statistics the percentiles interpolate between, by selection (each nth_element
  // on what lies above the previous one) rather than a full sort: the same values, in O(n).
  const auto rank = [&](double p) { return p / 100.0 * static_cast<double>(a.size() - 1); };
  std::vector<std::size_t> ks;
  for (double p : {50.0, 90.0, 95.0, 99.0}) {
    const std::size_t lo = static_cast<std::size_t>(rank(p));
    ks.push_back(lo);
    ks.push_back(std::min(lo + 1, a.size() - 1));
  }
  std::sort(ks.begin(), ks.end());
  ks.erase(std::unique(ks.begin(), ks.end()), ks.end());
  std::size_t from = 0;
  for (std::size_t k : ks) {
    std::nth_element(a.begin() + static_cast<std::ptrdiff_t>(from), a.begin() + static_cast<std::ptrdiff_t>(k), a.end());
    from = k + 1;
  }
  auto pct = [&](double p) {
    const double pos = rank(p);
    const std::size_t lo = static_cast<std::size_t>(pos), hi = std::min(lo + 1, a.size() - 1);
    const double x = a[lo], y = a[hi];
    return x + (y - x) * (pos - static_cast<double>(lo));
  };
  const double n = static_cast<double>(a.size());
  s.mean_abs = sum / n;
  s.std_abs = std::sqrt(std::max(0.0, sum2 / n - s.mean_abs * s.mean_abs));
  s.rmse = std::sqrt(sum2 / n);
  s.median_abs = pct(50);
  s.max_abs = *std::max_element(a.begin(), a.end());
  s.mean_signed = sum_signed / n;
  s.p90 = pct(90);
  s.p95 = pct(95);
  s.p99 = pct(99);
  const double top = std::max(s.max_abs, 1e-12);
  s.histogram.assign(static_cast<std::size_t>(bins), 0);
  for (int k = 0; k <= bins; ++k) s.histogram_edges.push_back(top * k / bins);
  for (double v : a) ++s.histogram[std::min(static_cast<std::size_t>(bins - 1), static_cast<std::size_t>(v / top * bins))];
  return s;
}

}  // namespace bench
