#include "src/c2m/c2m.h"

#include <algorithm>
#include <cstdint>
#include <cmath>
#include <stdexcept>

#include "src/util/parallel.h"

namespace bench {

C2MSign parseC2MSign(const std::string& s) {
  if (s == "pseudonormal") return C2MSign::PseudoNormal;
  if (s == "face") return C2MSign::Face;
  throw std::invalid_argument("the sign must be pseudonormal (the side of the surface, right at edges and corners) or face (the nearest "
                              "triangle's normal, as CloudCompare), not '" + s + "'");
}

const char* toString(C2MSign s) { return s == C2MSign::Face ? "face" : "pseudonormal"; }

void C2MOptions::validate() const {
  if (!(max_distance > 0)) throw std::invalid_argument("c2m: max_distance must be positive");
}

std::vector<float> cloudToMeshDistances(const std::vector<Eigen::Vector3f>& points, const AabbTree& tree, const C2MOptions& o,
                                        const PseudoNormals* normals) {
  o.validate();
  if (tree.triangles() == 0) throw std::invalid_argument("c2m: the mesh has no (non-degenerate) triangles");
  const bool pseudo = o.signed_distance && o.sign == C2MSign::PseudoNormal;
  if (pseudo && !normals) throw std::invalid_argument("c2m: signing by pseudo-normals needs the mesh's pseudo-normals");
  std::vector<float> d(points.size(), std::numeric_limits<float>::quiet_NaN());
  // Points are visited in Morton (Z-curve) order, so that consecutive queries are near each other
  // and the previous point's triangle bounds the next search.
  Eigen::Vector3f lo = Eigen::Vector3f::Constant(std::numeric_limits<float>::max()), hi = -lo;
  for (const auto& p : points)
    if (p.allFinite()) {
      lo = lo.cwiseMin(p);
      hi = hi.cwiseMax(p);
    }
  const Eigen::Vector3f ext = (hi - lo).cwiseMax(1e-12f);
  auto spread = [](std::uint64_t x) {  // 21 bits -> every third bit
    x &= 0x1fffff;
    x = (x | x << 32) & 0x1f00000000ffffull;
    x = (x | x << 16) & 0x1f0000ff0000ffull;
    x = (x | x << 8) & 0x100f00f00f00f00full;
    x = (x | x << 4) & 0x10c30c30c30c30c3ull;
    x = (x | x << 2) & 0x1249249249249249ull;
    return x;
  };
  std::vector<std::pair<std::uint64_t, std::uint32_t>> order(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) {
    std::uint64_t key = ~0ull;
    if (points[i].allFinite()) {
      const Eigen::Vector3f q = ((points[i] - lo).cwiseQuotient(ext) * 2097151.0f).cwiseMax(0.0f).cwiseMin(2097151.0f);
      key = spread(static_cast<std::uint64_t>(q.x())) | spread(static_cast<std::uint64_t>(q.y())) << 1 | spread(static_cast<std::uint64_t>(q.z())) << 2;
    }
    order[i] = {key, static_cast<std::uint32_t>(i)};
  }
  // LSD radix sort on the 63-bit keys, 16 bits a pass (faster than a comparison sort here).
  {
    std::vector<std::pair<std::uint64_t, std::uint32_t>> tmp(order.size());
    std::vector<std::size_t> count(65537);
    for (int shift = 0; shift < 64; shift += 16) {
      std::fill(count.begin(), count.end(), 0);
      for (const auto& e : order) ++count[((e.first >> shift) & 0xffff) + 1];
      for (std::size_t k = 1; k < count.size(); ++k) count[k] += count[k - 1];
      for (const auto& e : order) tmp[count[(e.first >> shift) & 0xffff]++] = e;
      order.swap(tmp);
    }
  }
  parallelFor(points.size(), o.threads, [&](std::size_t b, std::size_t e) {
    int hint = -1;
    for (std::size_t k = b; k < e; ++k) {
      const std::size_t i = order[k].second;
      const Eigen::Vector3d p = points[i].cast<double>();
      if (!p.allFinite()) continue;
      const NearestTriangle n = tree.nearest(p, o.max_distance, hint);
      if (n.triangle < 0) continue;
      hint = n.triangle;
      double v = n.distance;
      if (o.signed_distance && (pseudo ? normals->at(n.triangle, n.region) : tree.normal(n.triangle)).dot(p - n.point) < 0) v = -v;
      d[i] = static_cast<float>(v);
    }
  });
  return d;
}

C2MStats c2mStatistics(const std::vector<float>& distances, const std::vector<double>& thresholds, int bins) {
  C2MStats s;
  s.points = distances.size();
  std::vector<double> a;
  a.reserve(distances.size());
  double sum_signed = 0;
  for (float v : distances) {
    if (!std::isfinite(v)) {
      ++s.invalid;
      continue;
    }
    a.push_back(std::abs(static_cast<double>(v)));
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
  std::sort(a.begin(), a.end());  // once, for the median and the percentiles
  auto pct = [&](double p) {
    const double pos = p / 100.0 * static_cast<double>(a.size() - 1);
    const std::size_t lo = static_cast<std::size_t>(pos), hi = std::min(lo + 1, a.size() - 1);
    return a[lo] + (a[hi] - a[lo]) * (pos - static_cast<double>(lo));
  };
  double sum = 0, sum2 = 0;
  for (double v : a) {
    sum += v;
    sum2 += v * v;
  }
  const double n = static_cast<double>(a.size());
  s.mean_abs = sum / n;
  s.std_abs = std::sqrt(std::max(0.0, sum2 / n - s.mean_abs * s.mean_abs));
  s.rmse = std::sqrt(sum2 / n);
  s.median_abs = pct(50);
  s.max_abs = a.back();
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
