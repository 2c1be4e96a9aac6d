#pragma once
// Meshes with known answers, shared by the tests.
#include "src/io/ply.h"

namespace bench {

// The unit cube [0, 1]^3 as 12 triangles, counter-clockwise seen from outside (outward normals).
inline TriangleMesh unitCubeMesh() {
  TriangleMesh m;
  for (int i = 0; i < 8; ++i) m.vertices.emplace_back(i & 1, (i >> 1) & 1, (i >> 2) & 1);
  const int f[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  for (const auto& q : f) {
    m.triangles.push_back({q[0], q[1], q[2]});
    m.triangles.push_back({q[0], q[2], q[3]});
  }
  return m;
}

}  // namespace bench
