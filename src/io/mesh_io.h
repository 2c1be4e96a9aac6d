#pragma once
// Reference meshes and 3D models: PLY and OBJ triangle (or polygon) meshes, ViSP's CAO models
// (with their load("...") includes) and VRML 2.0 (WRL) IndexedFaceSets. Polygons are
// triangulated on load (ear clipping in their best-fit plane). Errors name the file and line.
#include <string>
#include <vector>

#include "src/core/geometry.h"
#include "src/io/ply.h"

namespace bench {

struct Polygon3 {
  std::vector<int> vertices;  // indices into the vertex list
  std::string name;
};

// A polygon model as written (faces kept as polygons): what the model-based tracker uses.
struct PolygonModel {
  std::vector<Vec3> vertices;
  std::vector<Polygon3> faces;
  std::vector<std::array<int, 2>> lines;  // CAO 3D lines that belong to no face
  std::vector<std::string> warnings;      // e.g. cylinders and circles left out
};

PolygonModel readCao(const std::string& path);
PolygonModel readWrl(const std::string& path);
PolygonModel readObj(const std::string& path);

// Triangulates a model's faces: ear clipping up to kMaxEarClipVertices vertices a face; a larger
// face must be convex and is fanned (work linear in its size on any input). A face farther than
// planarity_tol (relative to its size) from its best-fit plane is an error naming it.
constexpr std::size_t kMaxEarClipVertices = 512;
TriangleMesh triangulate(const PolygonModel& m, const std::string& source, double planarity_tol = 0.05);

// Any supported file as a triangle mesh, transformed by `model_to_world`.
TriangleMesh readMesh(const std::string& path, const Pose& model_to_world = Pose::Identity());

}  // namespace bench
