#include "src/c2m/pseudo_normals.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>
#include <limits>
#include <cstdint>

namespace bench {

PseudoNormals::PseudoNormals(const std::vector<Eigen::Vector3d>& v, const std::vector<std::array<int, 3>>& t)
    : face_normal_(t.size(), Eigen::Vector3d::Zero()), corner_(t.size(), {-1, -1, -1}), edge_(t.size(), {-1, -1, -1}) {
  // Weld: one id per distinct position.
  std::vector<int> order(v.size()), weld(v.size());
  std::iota(order.begin(), order.end(), 0);
  auto less = [&](int a, int b) {
    const Eigen::Vector3d &p = v[static_cast<std::size_t>(a)], &q = v[static_cast<std::size_t>(b)];
    return p.x() != q.x() ? p.x() < q.x() : p.y() != q.y() ? p.y() < q.y() : p.z() < q.z();
  };
  std::sort(order.begin(), order.end(), less);
  int ids = 0;
  for (std::size_t k = 0; k < order.size(); ++k) {
    if (k > 0 && v[static_cast<std::size_t>(order[k])] != v[static_cast<std::size_t>(order[k - 1])]) ++ids;
    weld[static_cast<std::size_t>(order[k])] = ids;
  }
  position_.resize(order.empty() ? 0 : static_cast<std::size_t>(ids + 1));
  for (std::size_t k = 0; k < order.size(); ++k)
    position_[static_cast<std::size_t>(weld[static_cast<std::size_t>(order[k])])] = v[static_cast<std::size_t>(order[k])];

  // Faces (the degenerate ones, which the tree leaves out too, take no part) and one record per
  // directed edge.
  // A directed edge: its higher vertex, and which face and corner it starts from (its lower
  // vertex is its group's); 8 bytes, so that a large mesh's edges stay small.
  struct HalfEdge {
    int hi;
    std::uint32_t ref;  // 3 * face + corner
  };
  if (t.size() > std::numeric_limits<std::uint32_t>::max() / 3) throw std::length_error("PseudoNormals: too many triangles");
  auto triOf = [](const HalfEdge& h) { return static_cast<std::size_t>(h.ref / 3); };
  auto slotOf = [](const HalfEdge& h) { return static_cast<std::size_t>(h.ref % 3); };
  std::vector<int> faces_at(position_.size(), 0), first_at(position_.size(), -1);
  std::vector<std::size_t> start(position_.size() + 1, 0);  // directed edges by their lower vertex, counted first
  for (std::size_t i = 0; i < t.size(); ++i) {
    const Eigen::Vector3d& a = v[static_cast<std::size_t>(t[i][0])];
    const Eigen::Vector3d& b = v[static_cast<std::size_t>(t[i][1])];
    const Eigen::Vector3d& c = v[static_cast<std::size_t>(t[i][2])];
    const Eigen::Vector3d n = (b - a).cross(c - a);
    if (!(n.norm() > 1e-14)) continue;
    face_normal_[i] = n.normalized();
    for (int k = 0; k < 3; ++k) {
      const int w = weld[static_cast<std::size_t>(t[i][static_cast<std::size_t>(k)])];
      corner_[i][static_cast<std::size_t>(k)] = w;
      ++faces_at[static_cast<std::size_t>(w)];
      if (first_at[static_cast<std::size_t>(w)] < 0) first_at[static_cast<std::size_t>(w)] = static_cast<int>(i);
    }
    for (int k = 0; k < 3; ++k)
      ++start[static_cast<std::size_t>(std::min(corner_[i][static_cast<std::size_t>(k)], corner_[i][static_cast<std::size_t>((k + 1) % 3)])) + 1];
  }
  // Edges: the directed edges grouped by their two vertices. Closed: exactly two faces, one in
  // each direction (consistently oriented).
  // Grouped by a counting sort on the lower vertex (each record written once, straight to its
  // group, in the faces' order), then by the higher one within each (few) group: linear, where
  // one comparison sort of all of them was the slowest step here. Stable, so a group keeps the
  // faces' order.
  for (std::size_t k = 1; k < start.size(); ++k) start[k] += start[k - 1];
  std::vector<HalfEdge> half(start.back());
  {
    std::vector<std::size_t> fill(start.begin(), start.end() - 1);
    for (std::size_t i = 0; i < t.size(); ++i) {
      if (corner_[i][0] < 0) continue;  // degenerate
      for (int k = 0; k < 3; ++k) {
        const int x = corner_[i][static_cast<std::size_t>(k)], y = corner_[i][static_cast<std::size_t>((k + 1) % 3)];
        half[fill[static_cast<std::size_t>(std::min(x, y))]++] = {std::max(x, y), static_cast<std::uint32_t>(3 * i + static_cast<std::size_t>(k))};
      }
    }
    for (std::size_t w = 0; w + 1 < start.size(); ++w)  // insertion sort: a vertex has a handful of edges
      for (std::size_t i = start[w] + 1; i < start[w + 1]; ++i)
        for (std::size_t j = i; j > start[w] && half[j - 1].hi > half[j].hi; --j) std::swap(half[j - 1], half[j]);
  }
  edge_faces_.reserve(half.size() / 2 + 1);  // a closed mesh has half as many edges as half-edges
  edge_closed_.reserve(half.size() / 2 + 1);
  // Forward: from the lower vertex to the higher one in the face's order.
  auto forward = [&](const HalfEdge& h) { return corner_[triOf(h)][slotOf(h)] < h.hi; };
  for (std::size_t w = 0; w + 1 < start.size(); ++w)
    for (std::size_t k = start[w]; k < start[w + 1];) {
      std::size_t e = k;
      while (e < start[w + 1] && half[e].hi == half[k].hi) ++e;
      const int id = static_cast<int>(edge_faces_.size());
      for (std::size_t j = k; j < e; ++j) edge_[triOf(half[j])][slotOf(half[j])] = id;
      const bool closed = e - k == 2 && forward(half[k]) != forward(half[k + 1]);
      edge_closed_.push_back(closed);
      edge_faces_.push_back({static_cast<int>(triOf(half[k])), e - k >= 2 ? static_cast<int>(triOf(half[k + 1])) : -1});
      open_edges_ += !closed;
      k = e;
    }
  // Vertices: closed when every edge at it is closed and its faces form one fan (walking across
  // the edges at the vertex from one face comes back to it after visiting all of them).
  vertex_closed_.assign(position_.size(), 0);
  for (std::size_t w = 0; w < position_.size(); ++w) {
    if (first_at[w] < 0) continue;  // no face: never the closest point
    const int start = first_at[w];
    int tri = start, came = -1, steps = 0;
    bool ok = true;
    do {
      const int out = leaving(tri, static_cast<int>(w), came);
      if (!edge_closed_[static_cast<std::size_t>(out)]) {
        ok = false;
        break;
      }
      tri = across(out, tri);
      came = out;
      ++steps;
    } while (tri != start && steps <= faces_at[w]);
    vertex_closed_[w] = ok && tri == start && steps == faces_at[w];
    open_vertices_ += !vertex_closed_[w];
  }
}

int PseudoNormals::cornerOf(int tri, int w) const {
  const auto& c = corner_[static_cast<std::size_t>(tri)];
  return c[0] == w ? 0 : c[1] == w ? 1 : 2;
}

int PseudoNormals::leaving(int tri, int w, int came) const {
  // The two edges of this face at w: from its corner at w, and into it.
  const int k = cornerOf(tri, w);
  const int e1 = edge_[static_cast<std::size_t>(tri)][static_cast<std::size_t>(k)],
            e2 = edge_[static_cast<std::size_t>(tri)][static_cast<std::size_t>((k + 2) % 3)];
  return e1 != came ? e1 : e2;
}

int PseudoNormals::across(int edge, int tri) const {
  const auto& two = edge_faces_[static_cast<std::size_t>(edge)];
  return two[0] == tri ? two[1] : two[0];
}

// The fan walked from `triangle` (a closed vertex's: every face at it, once), its faces in
// ascending order (the sum's order, so that it does not depend on where the walk began), each one's
// normal weighted by its angle at the vertex.
Eigen::Vector3d PseudoNormals::vertexNormal(int triangle, int w) const {
  int small[32];
  std::vector<int> large;
  int n = 0;
  auto add = [&](int f) {
    if (n < 32) {
      small[n++] = f;
      return;
    }
    if (large.empty()) large.assign(small, small + 32);
    large.push_back(f);
    ++n;
  };
  int tri = triangle, came = -1;
  do {
    add(tri);
    came = leaving(tri, w, came);
    tri = across(came, tri);
  } while (tri != triangle);
  int* faces = n <= 32 ? small : large.data();
  std::sort(faces, faces + n);
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (int j = 0; j < n; ++j) {
    const std::size_t f = static_cast<std::size_t>(faces[j]);
    const auto& c = corner_[f];
    const int k = cornerOf(faces[j], w);
    const Eigen::Vector3d& at = position_[static_cast<std::size_t>(c[static_cast<std::size_t>(k)])];
    const Eigen::Vector3d u = (position_[static_cast<std::size_t>(c[static_cast<std::size_t>((k + 1) % 3)])] - at).normalized(),
                          s = (position_[static_cast<std::size_t>(c[static_cast<std::size_t>((k + 2) % 3)])] - at).normalized();
    sum += std::acos(std::clamp(u.dot(s), -1.0, 1.0)) * face_normal_[f];
  }
  return sum;
}

Eigen::Vector3d PseudoNormals::at(int triangle, TriangleRegion region) const {
  const std::size_t i = static_cast<std::size_t>(triangle);
  auto edge = [&](int k) -> Eigen::Vector3d {
    const int e = edge_[i][static_cast<std::size_t>(k)];
    if (e < 0 || !edge_closed_[static_cast<std::size_t>(e)]) return face_normal_[i];
    const auto& two = edge_faces_[static_cast<std::size_t>(e)];  // closed: exactly two faces
    return face_normal_[static_cast<std::size_t>(two[0])] + face_normal_[static_cast<std::size_t>(two[1])];
  };
  auto vertex = [&](int k) -> Eigen::Vector3d {
    const int w = corner_[i][static_cast<std::size_t>(k)];
    return w >= 0 && vertex_closed_[static_cast<std::size_t>(w)] ? vertexNormal(triangle, w) : face_normal_[i];
  };
  switch (region) {
    case TriangleRegion::Face:
      return face_normal_[i];
    case TriangleRegion::EdgeAB:
      return edge(0);
    case TriangleRegion::EdgeBC:
      return edge(1);
    case TriangleRegion::EdgeCA:
      return edge(2);
    case TriangleRegion::VertexA:
      return vertex(0);
    case TriangleRegion::VertexB:
      return vertex(1);
    case TriangleRegion::VertexC:
      return vertex(2);
  }
  return face_normal_[i];
}

}  // namespace bench
