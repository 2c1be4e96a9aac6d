#pragma once
// A bounding-volume hierarchy of axis-aligned boxes over a triangle mesh, for exact nearest-
// triangle queries. Built and queried without recursion (explicit stacks), so large meshes do
// not overflow the stack. Degenerate (zero-area) triangles are left out at build time.
//
// Layout, for queries that are mostly memory traffic: a node is one 64-byte cache line holding
// both children's boxes (floats rounded outward, so a box distance is never larger than the exact
// one and no triangle is pruned wrongly), the triangles are stored in leaf order next to their
// plane, and a leaf's triangle is first tested against its plane (the distance to a triangle is
// at least the distance to its plane) before the exact closest point is computed.
#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <vector>

#include "src/c2m/point_triangle.h"

namespace bench {

struct NearestTriangle {
  int triangle = -1;  // index into the mesh's triangles; -1 when none within the search cap
  double distance = 0;
  Eigen::Vector3d point;
  TriangleRegion region = TriangleRegion::Face;
};

class AabbTree {
 public:
  AabbTree(const std::vector<Eigen::Vector3d>& vertices, const std::vector<std::array<int, 3>>& triangles);
  // Nearest triangle to p, considering only triangles closer than max_distance (infinite: all).
  // `hint`: a triangle likely to be near (e.g. the previous point's), tried first to bound the search.
  // Ties (equal squared distance) go to the lower triangle index, so the answer never depends on
  // the hint or the traversal order.
  NearestTriangle nearest(const Eigen::Vector3d& p, double max_distance, int hint = -1) const;
  std::size_t triangles() const { return tris_.size(); }
  std::size_t degenerate() const { return degenerate_; }
  // Unit normal of a triangle (from its vertex order).
  Eigen::Vector3d normal(int triangle) const;

 private:
  struct Node {                // 64 bytes: one cache line
    float lo[2][3], hi[2][3];  // the two children's boxes
    std::int32_t index[2];     // inner child: its node; leaf child: its first triangle
    std::int32_t count[2];     // leaf child: its number of triangles; 0 for an inner child
  };
  struct Tri {
    Eigen::Vector3d a, b, c, n;  // n: unit normal
    int id;
  };
  void testLeaf(const Eigen::Vector3d& p, int first, int count, int skip, double& best2, NearestTriangle& best) const;
  std::vector<Tri> tris_;  // in leaf order
  std::vector<int> slot_;  // input triangle -> index in tris_ (-1: degenerate)
  std::vector<Node> nodes_;
  int root_count_ = 0;  // > 0: the whole mesh is one leaf (nodes_ is empty)
  std::size_t degenerate_ = 0;
};

}  // namespace bench
