#pragma once
// The side of a mesh a point is on, by construction: the angle-weighted pseudo-normal (Bærentzen
// & Aanæs, "Signed distance computation using the angle weighted pseudonormal", 2005) of the
// feature the closest point lies on — the face's normal inside a face, the sum of the two faces'
// normals on an edge, the angle-weighted sum of the incident faces' normals at a vertex. For a
// closed, consistently oriented surface the sign of (p - closest) . pseudo-normal is the side of
// p, also at edges and corners where the nearest triangle's own normal can say the wrong thing.
// Vertices are welded by exact position (meshes stored with one vertex copy per face are common).
// Where the surface is not closed around an edge or a vertex (a boundary, three faces on one edge,
// faces oriented against each other, two fans meeting at one vertex), there is no inside there and
// the nearest triangle's normal is used, as CloudCompare does. Numerics only.
#include <Eigen/Core>
#include <array>
#include <cstddef>
#include <vector>

#include "src/c2m/point_triangle.h"

namespace bench {

class PseudoNormals {
 public:
  PseudoNormals(const std::vector<Eigen::Vector3d>& vertices, const std::vector<std::array<int, 3>>& triangles);
  // The normal that decides the side of a point whose closest point on `triangle` is in `region`
  // (unit length not guaranteed; only its direction matters).
  Eigen::Vector3d at(int triangle, TriangleRegion region) const;

  // Edges (between welded vertices) that are not shared by exactly two faces of opposite
  // orientation; vertices whose faces do not form one closed fan. Zero for a closed mesh.
  std::size_t openEdges() const { return open_edges_; }
  std::size_t openVertices() const { return open_vertices_; }
  std::size_t edges() const { return edge_faces_.size(); }
  std::size_t vertices() const { return position_.size(); }
  bool closed() const { return open_edges_ == 0 && open_vertices_ == 0; }

 private:
  std::vector<Eigen::Vector3d> face_normal_;  // per input triangle (zero: degenerate)
  std::vector<std::array<int, 3>> corner_;    // per input triangle: welded vertex of a, b, c
  std::vector<std::array<int, 3>> edge_;      // per input triangle: edge of ab, bc, ca
  // Per edge: its first two faces (-1: none); a closed edge's pseudo-normal is the sum of their
  // normals, formed when asked for (not stored: 24 bytes an edge).
  std::vector<std::array<int, 2>> edge_faces_;
  // Per welded vertex: its position. A closed vertex's pseudo-normal is formed when asked for
  // (points nearest to a vertex are few; the angles at every corner were 40 % of the build).
  std::vector<Eigen::Vector3d> position_;
  Eigen::Vector3d vertexNormal(int triangle, int vertex) const;
  // The walk around a vertex w: which of tri's corners is w; the edge at w by which the walk
  // leaves tri (the one it did not come by); the face across an edge from tri.
  int cornerOf(int tri, int w) const;
  int leaving(int tri, int w, int came) const;
  int across(int edge, int tri) const;
  std::vector<char> edge_closed_, vertex_closed_;
  std::size_t open_edges_ = 0, open_vertices_ = 0;
};

}  // namespace bench
