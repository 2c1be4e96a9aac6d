#pragma once
// A bounding-volume hierarchy of axis-aligned boxes over a triangle mesh, for exact nearest-
// triangle queries. Built and queried without recursion (explicit stacks), so large meshes do
// not overflow the stack. Degenerate (zero-area) triangles are left out at build time.
//
// Layout, for queries that are mostly memory traffic and branches: a node has four children, their
// boxes side by side as floats (rounded outward) so that one 4-wide vector computation gives all
// four box distances; a leaf is a block of up to four triangles, with each triangle's plane and
// the three side planes through its edges as floats, again four side by side, so that one vector
// computation gives a lower bound of the distance to each of them (the square distance to the
// plane plus the square of the largest distance outside a side plane: exact when the closest
// point is inside the face or on an edge). Only the triangles whose bound does not exceed the best distance
// found so far get the exact (double) closest-point computation. Float bounds are made
// conservative (boxes rounded outward, the rounding of the computation subtracted), so no
// triangle is ever pruned wrongly and the answer is the exact one. A run of queries near each
// other can share a start below the top levels (Start), which does not change the answer either.
#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <memory>
#include <vector>

#include "src/c2m/point_triangle.h"

namespace bench {

struct NearestTriangle {
  int triangle = -1;  // index into the mesh's triangles; -1 when none within the search cap
  double distance = 0;
  Eigen::Vector3d point = Eigen::Vector3d::Zero();
  TriangleRegion region = TriangleRegion::Face;
};

class AabbTree {
 public:
  static constexpr int kWidth = 4;  // children of a node, triangles of a leaf

 private:
  struct alignas(64) Node {
    float lo[3][kWidth], hi[3][kWidth];  // the children's boxes, by axis; an empty slot's box is empty (lo > hi)
    std::int32_t index[kWidth];          // inner child: its node; leaf child: its block
    std::int32_t count[kWidth];          // leaf child: its number of triangles; 0: inner child or empty slot
  };
  static Node emptyNode();  // every slot empty

 public:
  AabbTree(const std::vector<Eigen::Vector3d>& vertices, const std::vector<std::array<int, 3>>& triangles);
  // A region's start: the subtrees (at most kStartWidth) whose boxes meet the box lo..hi, found as
  // deep in the tree as that many allow. Every triangle that meets the box is in them, so the
  // nearest triangle to a point whose candidates (the ball of its best distance so far) lie in the
  // box is found from there. Meant for a run of queries near each other, the box their cell grown
  // by a margin.
  static constexpr int kStartWidth = kWidth * kWidth;
  struct Start {
    Node nodes[1 + kWidth];  // the subtrees as the grandchildren of nodes[0] (its children: nodes[1...])
    double lo[3], hi[3];     // the region
    bool useful = false;     // false: no deeper than the root
  };
  Start start(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi) const;
  // Nearest triangle to p, considering only triangles closer than max_distance (infinite: all).
  // `hint`: a triangle likely to be near (e.g. the previous point's), tried first to bound the search.
  // Ties (equal squared distance) go to the lower triangle index, so the answer never depends on
  // the hint or the traversal order.
  // `from`: a start (above) for points in its region, searched from there when their candidates
  // all lie in it — the same answer, the tree's top levels skipped.
  NearestTriangle nearest(const Eigen::Vector3d& p, double max_distance, int hint = -1, const Start* from = nullptr) const;
  // The square root of the mean of twice the triangles' areas: a typical edge length.
  double typicalEdge() const { return typical_edge_; }
  std::size_t triangles() const { return tris_.size(); }
  std::size_t degenerate() const { return degenerate_; }
  // Unit normal of a triangle (from its vertex order).
  Eigen::Vector3d normal(int triangle) const;

 private:
  struct alignas(16) Block {                 // the triangles tris_[kWidth * b, ...], side by side
    float n[3][kWidth], offset[kWidth];      // each one's plane n.x = offset (n: unit normal, as float)
    float m[3][3][kWidth], moff[3][kWidth];  // its edges' side planes m.x = moff (m: unit, in the plane, outward)
    float scale[kWidth];                     // the largest |x| + |y| + |z| of its corners: the bounds' rounding
  };
  struct Tri {                   // 16 bytes, where the corners themselves would be 80
    std::int32_t corner[3], id;  // indices into verts_; into the input triangles
  };
  const Eigen::Vector3d& vertex(const Tri& t, int k) const { return verts_[static_cast<std::size_t>(t.corner[k])]; }
  Eigen::Vector3d normalOf(const Tri& t) const;  // unit normal, from the vertex order
  struct Query;
  std::vector<Eigen::Vector3d> verts_;  // the mesh's vertices
  std::vector<Tri> tris_;               // in leaf order, leaf b's triangles from kWidth * b
  std::vector<int> slot_;               // input triangle -> index in tris_ (-1: degenerate)
  std::vector<Node> nodes_;
  std::unique_ptr<Block[]> blocks_;  // n_blocks_ of them
  std::size_t n_blocks_ = 0;
  std::size_t degenerate_ = 0;
  double typical_edge_ = 0;
};

}  // namespace bench
