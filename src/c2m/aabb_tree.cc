#include "src/c2m/aabb_tree.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <stdexcept>

namespace bench {
namespace {
constexpr int kLeaf = 4;

// The float nearest to x on the low (high) side: a float box contains the double box.
float floatDown(double x) {
  float f = static_cast<float>(x);
  if (static_cast<double>(f) > x) f = std::nextafter(f, -std::numeric_limits<float>::infinity());
  return f;
}
float floatUp(double x) {
  float f = static_cast<float>(x);
  if (static_cast<double>(f) < x) f = std::nextafter(f, std::numeric_limits<float>::infinity());
  return f;
}

double boxDistance2(const Eigen::Vector3d& p, const float* lo, const float* hi) {
  double d = 0;
  for (int k = 0; k < 3; ++k) {
    const double l = lo[k], h = hi[k];
    const double v = p[k] < l ? l - p[k] : (p[k] > h ? p[k] - h : 0.0);
    d += v * v;
  }
  return d;
}
}  // namespace

AabbTree::AabbTree(const std::vector<Eigen::Vector3d>& v, const std::vector<std::array<int, 3>>& t) {
  // The topology is built top down on one small contiguous array of centroids (floats: they
  // only choose the splits), permuted in place; the triangles are then stored once, in leaf
  // order, and the boxes filled in bottom up.
  struct Item {
    float centroid[3];
    int tri;
  };
  auto corner = [&](std::size_t i, int k) -> const Eigen::Vector3d& { return v[static_cast<std::size_t>(t[i][static_cast<std::size_t>(k)])]; };
  auto faceNormal = [&](std::size_t i) { return Eigen::Vector3d((corner(i, 1) - corner(i, 0)).cross(corner(i, 2) - corner(i, 0))); };
  std::vector<Item> items;
  items.reserve(t.size());
  for (std::size_t i = 0; i < t.size(); ++i) {
    if (!(faceNormal(i).norm() > 1e-14)) {  // zero-area (or NaN) triangles have no normal and no surface
      ++degenerate_;
      continue;
    }
    const Eigen::Vector3d c = (corner(i, 0) + corner(i, 1) + corner(i, 2)) / 3.0;
    items.push_back({{static_cast<float>(c.x()), static_cast<float>(c.y()), static_cast<float>(c.z())}, static_cast<int>(i)});
  }
  const int n_tris = static_cast<int>(items.size());
  if (n_tris <= kLeaf) {
    root_count_ = n_tris;
  } else {
    // Each job splits the range of one inner node at the median of its centroids along their
    // longest extent into the node's two children: a leaf range or a new inner node, whose own
    // job follows.
    struct Job {
      int node, first, count;
    };
    nodes_.reserve(static_cast<std::size_t>(2 * n_tris / kLeaf + 2));
    nodes_.emplace_back();
    std::vector<Job> stack = {{0, 0, n_tris}};
    while (!stack.empty()) {
      const Job j = stack.back();
      stack.pop_back();
      const auto begin = items.begin() + j.first, end = begin + j.count;
      float clo[3] = {begin->centroid[0], begin->centroid[1], begin->centroid[2]}, chi[3] = {clo[0], clo[1], clo[2]};
      for (auto it = begin; it != end; ++it)
        for (int k = 0; k < 3; ++k) {
          clo[k] = std::min(clo[k], it->centroid[k]);
          chi[k] = std::max(chi[k], it->centroid[k]);
        }
      int axis = 0;
      for (int k = 1; k < 3; ++k)
        if (chi[k] - clo[k] > chi[axis] - clo[axis]) axis = k;
      const int mid = j.first + j.count / 2;
      std::nth_element(begin, items.begin() + mid, end, [axis](const Item& x, const Item& y) { return x.centroid[axis] < y.centroid[axis]; });
      const int range[2][2] = {{j.first, mid - j.first}, {mid, j.first + j.count - mid}};
      for (int c = 0; c < 2; ++c) {
        if (range[c][1] <= kLeaf) {
          nodes_[static_cast<std::size_t>(j.node)].index[c] = range[c][0];
          nodes_[static_cast<std::size_t>(j.node)].count[c] = range[c][1];
        } else {
          const int child = static_cast<int>(nodes_.size());
          nodes_[static_cast<std::size_t>(j.node)].index[c] = child;
          nodes_[static_cast<std::size_t>(j.node)].count[c] = 0;
          nodes_.emplace_back();
          stack.push_back({child, range[c][0], range[c][1]});
        }
      }
    }
  }
  tris_.reserve(items.size());
  for (const Item& it : items) {
    const std::size_t i = static_cast<std::size_t>(it.tri);
    tris_.push_back({corner(i, 0), corner(i, 1), corner(i, 2), faceNormal(i).normalized(), it.tri});
  }
  std::vector<Item>().swap(items);
  // Boxes, bottom up: a child node always comes after its parent.
  for (std::size_t i = nodes_.size(); i-- > 0;) {
    Node& node = nodes_[i];
    for (int c = 0; c < 2; ++c) {
      if (node.count[c] > 0) {
        Eigen::Vector3d lo = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity()), hi = -lo;
        for (int k = node.index[c]; k < node.index[c] + node.count[c]; ++k) {
          const Tri& tr = tris_[static_cast<std::size_t>(k)];
          lo = lo.cwiseMin(tr.a).cwiseMin(tr.b).cwiseMin(tr.c);
          hi = hi.cwiseMax(tr.a).cwiseMax(tr.b).cwiseMax(tr.c);
        }
        for (int k = 0; k < 3; ++k) {
          node.lo[c][k] = floatDown(lo[k]);
          node.hi[c][k] = floatUp(hi[k]);
        }
      } else {
        const Node& child = nodes_[static_cast<std::size_t>(node.index[c])];
        for (int k = 0; k < 3; ++k) {  // already rounded outward
          node.lo[c][k] = std::min(child.lo[0][k], child.lo[1][k]);
          node.hi[c][k] = std::max(child.hi[0][k], child.hi[1][k]);
        }
      }
    }
  }
  slot_.assign(t.size(), -1);
  for (std::size_t k = 0; k < tris_.size(); ++k) slot_[static_cast<std::size_t>(tris_[k].id)] = static_cast<int>(k);
}

void AabbTree::testLeaf(const Eigen::Vector3d& p, int first, int count, int skip, double& best2, NearestTriangle& best) const {
  double bound = std::sqrt(best2);
  for (int k = first; k < first + count; ++k) {
    if (k == skip) continue;  // the hint, tested already
    const Tri& t = tris_[static_cast<std::size_t>(k)];
    const Eigen::Vector3d pa = p - t.a;
    // The plane's distance bounds the triangle's from below; skipped only when it is beyond the
    // best by far more than the rounding of either (ties must still reach the exact test).
    if (std::abs(t.n.dot(pa)) > bound + 1e-12 * pa.lpNorm<1>()) continue;
    const ClosestPoint c = closestPointOnTriangle(p, t.a, t.b, t.c);
    if (c.distance2 < best2 || (c.distance2 == best2 && best.triangle >= 0 && t.id < best.triangle)) {
      best2 = c.distance2;
      bound = std::sqrt(best2);
      best.triangle = t.id;
      best.point = c.point;
      best.region = c.region;
    }
  }
}

NearestTriangle AabbTree::nearest(const Eigen::Vector3d& p, double max_distance, int hint) const {
  NearestTriangle best;
  if (tris_.empty()) return best;
  double best2 = std::isfinite(max_distance) ? max_distance * max_distance : std::numeric_limits<double>::infinity();
  int skip = -1;
  if (hint >= 0 && static_cast<std::size_t>(hint) < slot_.size() && slot_[static_cast<std::size_t>(hint)] >= 0) {
    skip = slot_[static_cast<std::size_t>(hint)];
    const Tri& t = tris_[static_cast<std::size_t>(skip)];
    const ClosestPoint c = closestPointOnTriangle(p, t.a, t.b, t.c);
    if (c.distance2 <= best2) {
      best2 = c.distance2;
      best.triangle = t.id;
      best.point = c.point;
      best.region = c.region;
    }
  }
  if (root_count_ > 0) {
    testLeaf(p, 0, root_count_, skip, best2, best);
  } else {
    // Depth-first, nearer child first; an entry is skipped when its box is farther than the best.
    // The tree is balanced (median splits), so its depth is about log2(n / 4): 128 entries suffice.
    struct Entry {
      double d2;
      int index, count;  // count > 0: a leaf's triangles; else an inner node
    };
    Entry stack[128];
    int top = 0;
    Entry e{0.0, 0, 0};
    for (;;) {
      if (e.d2 <= best2) {
        if (e.count > 0) {
          testLeaf(p, e.index, e.count, skip, best2, best);
        } else {
          // Into the nearer child at once; the farther one waits on the stack.
          const Node& n = nodes_[static_cast<std::size_t>(e.index)];
          const double d0 = boxDistance2(p, n.lo[0], n.hi[0]), d1 = boxDistance2(p, n.lo[1], n.hi[1]);
          const int near = d1 < d0 ? 1 : 0, far = 1 - near;
          const double dn = near ? d1 : d0, df = near ? d0 : d1;
          if (df <= best2) {
            if (top == 128) throw std::length_error("AabbTree: traversal stack exhausted");
            stack[top++] = {df, n.index[far], n.count[far]};
          }
          if (dn <= best2) {
            e = {dn, n.index[near], n.count[near]};
            continue;
          }
        }
      }
      if (top == 0) break;
      e = stack[--top];
    }
  }
  if (best.triangle >= 0) best.distance = std::sqrt(best2);
  return best;
}

Eigen::Vector3d AabbTree::normal(int triangle) const {
  const int s = slot_.at(static_cast<std::size_t>(triangle));
  return s >= 0 ? tris_[static_cast<std::size_t>(s)].n : Eigen::Vector3d::Zero();
}

}  // namespace bench
