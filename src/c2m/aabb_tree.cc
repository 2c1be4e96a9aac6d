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
double boxDistance2(const Eigen::Vector3d& p, const Eigen::Vector3d& lo, const Eigen::Vector3d& hi) {
  double d = 0;
  for (int k = 0; k < 3; ++k) {
    const double v = p[k] < lo[k] ? lo[k] - p[k] : (p[k] > hi[k] ? p[k] - hi[k] : 0.0);
    d += v * v;
  }
  return d;
}
}  // namespace

AabbTree::AabbTree(const std::vector<Eigen::Vector3d>& v, const std::vector<std::array<int, 3>>& t) : normal_(t.size(), Eigen::Vector3d::Zero()) {
  for (std::size_t i = 0; i < t.size(); ++i) {
    const Tri tri{v[static_cast<std::size_t>(t[i][0])], v[static_cast<std::size_t>(t[i][1])], v[static_cast<std::size_t>(t[i][2])], static_cast<int>(i)};
    const Eigen::Vector3d n = (tri.b - tri.a).cross(tri.c - tri.a);
    if (!(n.norm() > 1e-14)) {  // zero-area (or NaN) triangles have no normal and no surface
      ++degenerate_;
      continue;
    }
    normal_[i] = n.normalized();
    tris_.push_back(tri);
  }
  slot_.assign(t.size(), -1);
  for (std::size_t k = 0; k < tris_.size(); ++k) slot_[static_cast<std::size_t>(tris_[k].id)] = static_cast<int>(k);
  order_.resize(tris_.size());
  std::iota(order_.begin(), order_.end(), 0);
  if (tris_.empty()) return;
  std::vector<Eigen::Vector3d> centroid(tris_.size());
  for (std::size_t i = 0; i < tris_.size(); ++i) centroid[i] = (tris_[i].a + tris_[i].b + tris_[i].c) / 3.0;
  struct Job {
    int node, first, count;
  };
  nodes_.reserve(2 * tris_.size() / kLeaf + 2);
  nodes_.emplace_back();
  std::vector<Job> stack = {{0, 0, static_cast<int>(tris_.size())}};
  while (!stack.empty()) {
    const Job j = stack.back();
    stack.pop_back();
    Eigen::Vector3d lo = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity()), hi = -lo;
    Eigen::Vector3d clo = lo, chi = hi;
    for (int k = j.first; k < j.first + j.count; ++k) {
      const Tri& tr = tris_[static_cast<std::size_t>(order_[static_cast<std::size_t>(k)])];
      for (const auto* q : {&tr.a, &tr.b, &tr.c}) {
        lo = lo.cwiseMin(*q);
        hi = hi.cwiseMax(*q);
      }
      clo = clo.cwiseMin(centroid[static_cast<std::size_t>(order_[static_cast<std::size_t>(k)])]);
      chi = chi.cwiseMax(centroid[static_cast<std::size_t>(order_[static_cast<std::size_t>(k)])]);
    }
    nodes_[static_cast<std::size_t>(j.node)].lo = lo;
    nodes_[static_cast<std::size_t>(j.node)].hi = hi;
    if (j.count <= kLeaf) {
      nodes_[static_cast<std::size_t>(j.node)].first = j.first;
      nodes_[static_cast<std::size_t>(j.node)].count = j.count;
      continue;
    }
    int axis = 0;
    const Eigen::Vector3d ext = chi - clo;
    if (ext[1] > ext[axis]) axis = 1;
    if (ext[2] > ext[axis]) axis = 2;
    const int mid = j.first + j.count / 2;
    std::nth_element(order_.begin() + j.first, order_.begin() + mid, order_.begin() + j.first + j.count,
                     [&](int x, int y) { return centroid[static_cast<std::size_t>(x)][axis] < centroid[static_cast<std::size_t>(y)][axis]; });
    const int l = static_cast<int>(nodes_.size()), r = l + 1;
    nodes_.emplace_back();
    nodes_.emplace_back();
    nodes_[static_cast<std::size_t>(j.node)].left = l;
    nodes_[static_cast<std::size_t>(j.node)].right = r;
    stack.push_back({l, j.first, mid - j.first});
    stack.push_back({r, mid, j.first + j.count - mid});
  }
}

NearestTriangle AabbTree::nearest(const Eigen::Vector3d& p, double max_distance, int hint) const {
  NearestTriangle best;
  if (tris_.empty()) return best;
  double best2 = std::isfinite(max_distance) ? max_distance * max_distance : std::numeric_limits<double>::infinity();
  if (hint >= 0 && static_cast<std::size_t>(hint) < slot_.size() && slot_[static_cast<std::size_t>(hint)] >= 0) {
    const Tri& t = tris_[static_cast<std::size_t>(slot_[static_cast<std::size_t>(hint)])];
    const ClosestPoint c = closestPointOnTriangle(p, t.a, t.b, t.c);
    if (c.distance2 <= best2) {
      best2 = c.distance2;
      best.triangle = t.id;
      best.point = c.point;
      best.region = c.region;
    }
  }
  // Depth-first, nearer child first; a node is skipped when its box is farther than the best.
  // The tree is balanced (median splits), so its depth is about log2(n / 4): 128 entries suffice.
  std::pair<double, int> stack[128];
  int top = 0;
  stack[top++] = {boxDistance2(p, nodes_[0].lo, nodes_[0].hi), 0};
  while (top > 0) {
    const auto [d2, ni] = stack[--top];
    if (d2 > best2) continue;
    const Node& n = nodes_[static_cast<std::size_t>(ni)];
    if (n.left < 0) {
      for (int k = n.first; k < n.first + n.count; ++k) {
        const Tri& t = tris_[static_cast<std::size_t>(order_[static_cast<std::size_t>(k)])];
        const ClosestPoint c = closestPointOnTriangle(p, t.a, t.b, t.c);
        if (c.distance2 < best2 || (c.distance2 == best2 && best.triangle >= 0 && t.id < best.triangle)) {
          best2 = c.distance2;
          best.triangle = t.id;
          best.point = c.point;
          best.region = c.region;
        }
      }
      continue;
    }
    const double dl = boxDistance2(p, nodes_[static_cast<std::size_t>(n.left)].lo, nodes_[static_cast<std::size_t>(n.left)].hi);
    const double dr = boxDistance2(p, nodes_[static_cast<std::size_t>(n.right)].lo, nodes_[static_cast<std::size_t>(n.right)].hi);
    if (top + 2 > 128) throw std::length_error("AabbTree: traversal stack exhausted");
    if (dl < dr) {
      stack[top++] = {dr, n.right};
      stack[top++] = {dl, n.left};
    } else {
      stack[top++] = {dl, n.left};
      stack[top++] = {dr, n.right};
    }
  }
  if (best.triangle >= 0) best.distance = std::sqrt(best2);
  return best;
}

Eigen::Vector3d AabbTree::normal(int triangle) const { return normal_.at(static_cast<std::size_t>(triangle)); }

}  // namespace bench
