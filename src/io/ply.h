#pragma once
// Point clouds and triangle meshes in PLY (binary little-endian written; ASCII and binary read).
#include <array>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>

namespace bench {

struct PointCloud {
  std::vector<Eigen::Vector3f> points;
  std::vector<std::array<std::uint8_t, 3>> colors;                  // empty or one per point
  std::vector<std::pair<std::string, std::vector<float>>> scalars;  // named per-point fields
  std::size_t size() const { return points.size(); }
};

struct TriangleMesh {
  std::vector<Eigen::Vector3d> vertices;
  std::vector<std::array<int, 3>> triangles;
  std::vector<std::array<std::uint8_t, 3>> vertex_colors;  // optional
};

// A cloud's arrays held elsewhere, written without copying them (large clouds).
struct PointCloudView {
  const std::vector<Eigen::Vector3f>* points = nullptr;
  const std::vector<std::array<std::uint8_t, 3>>* colors = nullptr;  // null or one per point
  std::vector<std::pair<std::string, const std::vector<float>*>> scalars;
};

void writePly(const std::string& path, const PointCloud& cloud);  // atomic, binary
void writePly(const std::string& path, const PointCloudView& cloud);
void writePly(const std::string& path, const TriangleMesh& mesh);  // atomic, binary
// Reads the vertex element (x, y, z, optional red/green/blue and other scalar properties).
PointCloud readPlyCloud(const std::string& path);
// Reads vertices and faces (polygons are fanned into triangles).
TriangleMesh readPlyMesh(const std::string& path);

}  // namespace bench
