#pragma once
// Exact closest point on a triangle (Ericson, Real-Time Collision Detection, 5.1.5), with the
// Voronoi region it falls in. Numerics only.
#include <Eigen/Core>

namespace bench {

enum class TriangleRegion { Face, EdgeAB, EdgeBC, EdgeCA, VertexA, VertexB, VertexC };

struct ClosestPoint {
  Eigen::Vector3d point;
  double distance2;
  TriangleRegion region;
};

ClosestPoint closestPointOnTriangle(const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c);

}  // namespace bench
