#pragma once
// A bounding-volume hierarchy of axis-aligned boxes over a triangle mesh, for exact nearest-
// triangle queries. Built and queried without recursion (explicit stacks), so large meshes do
// not overflow the stack. Degenerate (zero-area) triangles are left out at build time.
#include <Eigen/Core>
#include <array>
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
  NearestTriangle nearest(const Eigen::Vector3d& p, double max_distance, int hint = -1) const;
  std::size_t triangles() const { return tris_.size(); }
  std::size_t degenerate() const { return degenerate_; }
  // Unit normal of a triangle (from its vertex order).
  Eigen::Vector3d normal(int triangle) const;

 private:
  struct Node {
    Eigen::Vector3d lo, hi;
    int left = -1, right = -1;  // children, or -1 for a leaf
    int first = 0, count = 0;   // leaf: range in order_
  };
  struct Tri {
    Eigen::Vector3d a, b, c;
    int id;
  };
  std::vector<Tri> tris_;
  std::vector<int> slot_;                // input triangle -> index in tris_ (-1: degenerate)
  std::vector<Eigen::Vector3d> normal_;  // per input triangle (zero for degenerate ones)
  std::vector<int> order_;
  std::vector<Node> nodes_;
  std::size_t degenerate_ = 0;
};

}  // namespace bench
