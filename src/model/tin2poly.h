#pragma once
// TIN to polygon model (the model-aided tracking paper's conversion): triangles that share an edge
// and have parallel normals are grown into regions (iteratively, so large meshes do not overflow
// the stack); each region's outline is made of the edges used by one of its triangles only,
// chained end to start into closed loops (an outer loop and its holes), collinear vertices
// dropped; faces keep the triangles' orientation (outward normals for a closed, outward mesh).
// Numerics only.
#include <vector>

#include "src/io/mesh_io.h"

namespace bench {

struct TinToPolyOptions {
  double angle_tol_deg = 1.0;   // normals closer than this are parallel
  double collinear_tol = 1e-9;  // relative; vertices on a straight outline are dropped
  // Throws bench::Error naming the option: angle_tol_deg in (0, 90], collinear_tol in [0, 1).
  void validate() const;
};

struct PolygonFace {
  std::vector<int> outer;               // vertex indices, counter-clockwise about the normal
  std::vector<std::vector<int>> holes;  // clockwise about the normal
  Vec3 normal;
  std::size_t triangles = 0;
};

struct TinToPolyResult {
  std::vector<Vec3> vertices;
  std::vector<PolygonFace> faces;
};

// Throws bench::Error for options out of range and for a mesh with no proper triangle (all
// degenerate): no model is better than an empty one that looks written.
TinToPolyResult tinToPolygons(const TriangleMesh& mesh, const TinToPolyOptions& o = {});

// As a PolygonModel (a face with holes becomes one keyhole polygon: each hole joined to the
// outer loop by a bridge to its nearest outer vertex).
PolygonModel toPolygonModel(const TinToPolyResult& r);
// ViSP CAO (V1, faces from points) and VRML 2.0 text.
std::string formatCao(const PolygonModel& m);
std::string formatWrl(const PolygonModel& m);

}  // namespace bench
