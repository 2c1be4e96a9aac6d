// TIN to polygon: known answers (a cube's 12 triangles become 6 quads; an L-shaped coplanar region
// one hexagon; a square ring one face with a hole), outward normals, large meshes, CAO round trip.
#include <gtest/gtest.h>

#include "src/model/tin2poly.h"
#include "tests/test_meshes.h"
#include "tests/test_paths.h"

namespace bench {
namespace {

TriangleMesh cube() { return unitCubeMesh(); }

// Unit squares at the given cells of the z = 0 plane, two triangles each, shared vertices.
TriangleMesh squares(const std::vector<std::pair<int, int>>& cells, int n) {
  TriangleMesh m;
  for (int y = 0; y <= n; ++y)
    for (int x = 0; x <= n; ++x) m.vertices.emplace_back(x, y, 0);
  auto v = [&](int x, int y) { return y * (n + 1) + x; };
  for (const auto& [x, y] : cells) {
    m.triangles.push_back({v(x, y), v(x + 1, y), v(x + 1, y + 1)});
    m.triangles.push_back({v(x, y), v(x + 1, y + 1), v(x, y + 1)});
  }
  return m;
}

TEST(TinToPoly, CubeBecomesSixOutwardQuads) {
  const TinToPolyResult r = tinToPolygons(cube());
  ASSERT_EQ(r.faces.size(), 6u);
  for (const auto& f : r.faces) {
    EXPECT_EQ(f.outer.size(), 4u);
    EXPECT_TRUE(f.holes.empty());
    Vec3 c = Vec3::Zero();
    for (int i : f.outer) c += r.vertices[static_cast<std::size_t>(i)];
    c /= 4;
    EXPECT_GT(f.normal.dot(c - Vec3(0.5, 0.5, 0.5)), 0.4);  // outward
    // The loop winds counter-clockwise about the normal.
    Vec3 s = Vec3::Zero();
    for (std::size_t i = 0; i < 4; ++i)
      s += r.vertices[static_cast<std::size_t>(f.outer[i])].cross(r.vertices[static_cast<std::size_t>(f.outer[(i + 1) % 4])]);
    EXPECT_GT(s.dot(f.normal), 0);
  }
}

TEST(TinToPoly, LShapedRegionBecomesOneHexagon) {
  const TinToPolyResult r = tinToPolygons(squares({{0, 0}, {1, 0}, {0, 1}}, 2));
  ASSERT_EQ(r.faces.size(), 1u);
  EXPECT_EQ(r.faces[0].outer.size(), 6u);  // collinear midpoints of the outline dropped
  EXPECT_EQ(r.faces[0].triangles, 6u);
}

TEST(TinToPoly, SquareRingHasAHole) {
  std::vector<std::pair<int, int>> ring;
  for (int y = 0; y < 3; ++y)
    for (int x = 0; x < 3; ++x)
      if (!(x == 1 && y == 1)) ring.emplace_back(x, y);
  const TinToPolyResult r = tinToPolygons(squares(ring, 3));
  ASSERT_EQ(r.faces.size(), 1u);
  EXPECT_EQ(r.faces[0].outer.size(), 4u);
  ASSERT_EQ(r.faces[0].holes.size(), 1u);
  EXPECT_EQ(r.faces[0].holes[0].size(), 4u);
  const PolygonModel m = toPolygonModel(r);
  EXPECT_EQ(m.faces[0].vertices.size(), 4u + 4u + 2u);  // keyhole: outer, hole, bridge back
}

TEST(TinToPoly, LargePlaneDoesNotRecurse) {
  std::vector<std::pair<int, int>> cells;
  for (int y = 0; y < 300; ++y)
    for (int x = 0; x < 300; ++x) cells.emplace_back(x, y);
  const TinToPolyResult r = tinToPolygons(squares(cells, 300));  // 180,000 triangles
  ASSERT_EQ(r.faces.size(), 1u);
  EXPECT_EQ(r.faces[0].outer.size(), 4u);
}

TEST(TinToPoly, CaoRoundTrip) {
  const PolygonModel m = toPolygonModel(tinToPolygons(cube()));
  const std::string p = writeText(scratchDir("tin2poly"), "cube.cao", formatCao(m));
  const PolygonModel back = readCao(p);
  EXPECT_EQ(back.faces.size(), 6u);
  EXPECT_EQ(back.vertices.size(), 8u);
  EXPECT_EQ(triangulate(back, p).triangles.size(), 12u);
}

}  // namespace
}  // namespace bench
