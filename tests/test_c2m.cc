// C2M: exact distances to triangles and a cube (closed-form answers), signs, the Table-1 block on
// a cloud with known noise, ViSP model loading, and bad input.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <random>

#include "src/c2m/c2m.h"
#include "src/io/mesh_io.h"
#include "src/util/subprocess.h"
#include "src/util/text.h"
#include "src/util/error.h"
#include "tests/test_meshes.h"
#include "tests/test_paths.h"

namespace bench {
namespace {

using V = Eigen::Vector3d;

TEST(PointTriangle, FaceEdgeAndVertexRegions) {
  const V a(0, 0, 0), b(1, 0, 0), c(0, 1, 0);
  auto q = [&](double x, double y, double z) { return closestPointOnTriangle(V(x, y, z), a, b, c); };
  EXPECT_EQ(q(0.2, 0.2, 0.5).region, TriangleRegion::Face);
  EXPECT_NEAR(std::sqrt(q(0.2, 0.2, 0.5).distance2), 0.5, 1e-15);
  EXPECT_EQ(q(0.5, -1, 0).region, TriangleRegion::EdgeAB);
  EXPECT_NEAR(std::sqrt(q(0.5, -1, 0).distance2), 1.0, 1e-15);
  EXPECT_EQ(q(1, 1, 0).region, TriangleRegion::EdgeBC);
  EXPECT_NEAR(std::sqrt(q(1, 1, 0).distance2), std::sqrt(0.5), 1e-15);
  EXPECT_EQ(q(-1, 0.5, 0).region, TriangleRegion::EdgeCA);
  EXPECT_EQ(q(-1, -1, 1).region, TriangleRegion::VertexA);
  EXPECT_NEAR(std::sqrt(q(-1, -1, 1).distance2), std::sqrt(3.0), 1e-15);
  EXPECT_EQ(q(2, -0.5, 0).region, TriangleRegion::VertexB);
  EXPECT_EQ(q(-0.5, 2, 0).region, TriangleRegion::VertexC);
  EXPECT_NEAR(std::sqrt(q(-0.5, 2, 0).distance2), std::sqrt(0.25 + 1.0), 1e-15);
}

TriangleMesh unitCube() { return unitCubeMesh(); }

TEST(C2M, CubeDistancesAndSigns) {
  const TriangleMesh m = unitCube();
  const AabbTree tree(m.vertices, m.triangles);
  const PseudoNormals normals(m.vertices, m.triangles);
  std::vector<Eigen::Vector3f> pts = {{0.5f, 0.5f, 1.5f}, {0.5f, 0.5f, 0.9f}, {2.f, 2.f, 2.f}, {0.5f, -0.25f, 0.5f}, {1.5f, 0.5f, -1.f}};
  C2MOptions o;
  const std::vector<float> d = cloudToMeshDistances(pts, tree, o, &normals);
  EXPECT_NEAR(d[0], 0.5, 1e-6);             // above the top face: outside, positive
  EXPECT_NEAR(d[1], -0.1, 1e-6);            // inside, below the top face: negative
  EXPECT_NEAR(d[2], std::sqrt(3.0), 1e-6);  // nearest is the corner (1, 1, 1)
  EXPECT_NEAR(d[3], 0.25, 1e-6);
  EXPECT_NEAR(d[4], std::sqrt(0.25 + 1.0), 1e-6);  // nearest is the edge x = 1, z = 0
  o.signed_distance = false;
  EXPECT_NEAR(cloudToMeshDistances(pts, tree, o)[1], 0.1, 1e-6);
  o.max_distance = 1.0;
  const auto capped = cloudToMeshDistances(pts, tree, o);
  EXPECT_TRUE(std::isnan(capped[2]));  // beyond the cap: no distance, never a silent zero
  EXPECT_NEAR(capped[0], 0.5, 1e-6);
}

TEST(C2M, MatchesBruteForceOnARandomMesh) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> U(-1, 1);
  TriangleMesh m;
  for (int i = 0; i < 3000; ++i) {
    const V c(U(rng) * 5, U(rng) * 5, U(rng) * 5);
    const int b = static_cast<int>(m.vertices.size());
    for (int k = 0; k < 3; ++k) m.vertices.push_back(c + V(U(rng), U(rng), U(rng)) * 0.3);
    m.triangles.push_back({b, b + 1, b + 2});
  }
  const AabbTree tree(m.vertices, m.triangles);
  std::vector<Eigen::Vector3f> pts;
  for (int i = 0; i < 300; ++i) pts.emplace_back(static_cast<float>(U(rng) * 6), static_cast<float>(U(rng) * 6), static_cast<float>(U(rng) * 6));
  C2MOptions o;
  o.signed_distance = false;
  const auto d = cloudToMeshDistances(pts, tree, o);
  for (std::size_t i = 0; i < pts.size(); ++i) {
    double best = 1e9;
    for (const auto& t : m.triangles)
      best = std::min(best, closestPointOnTriangle(pts[i].cast<double>(), m.vertices[t[0]], m.vertices[t[1]], m.vertices[t[2]]).distance2);
    EXPECT_NEAR(d[i], std::sqrt(best), 1e-6);
  }
}

// The tree's float bounds never prune the answer: the nearest triangle (the lowest index among
// equally near ones) and its distance are brute force's to the bit, for a mesh far from the origin
// (the float rounding is largest there), with exact ties (a height field of right triangles, its
// vertices on a 1/8 grid), tiny and sliver triangles, points given as floats and as doubles that
// no float represents, with any hint and with a cap.
TEST(C2M, TreeEqualsBruteForceToTheBitFarFromTheOrigin) {
  const V o(40000.0, -25000.0, 3000.0);
  TriangleMesh m;
  const int n = 24;
  for (int y = 0; y <= n; ++y)
    for (int x = 0; x <= n; ++x) m.vertices.push_back(o + V(x * 0.125, y * 0.125, ((x * 7 + y * 3) % 5) * 0.125));
  for (int y = 0; y < n; ++y)
    for (int x = 0; x < n; ++x) {
      const int a = y * (n + 1) + x, b = a + 1, c = a + n + 2, d = a + n + 1;
      m.triangles.push_back({a, b, c});
      m.triangles.push_back({a, c, d});
    }
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> U(0, 1);
  for (int i = 0; i < 400; ++i) {  // tiny, sliver and ordinary triangles above the field
    const V c = o + V(U(rng) * 3, U(rng) * 3, 0.7 + U(rng));
    const double s = i % 3 == 0 ? 1e-4 : i % 3 == 1 ? 0.3 : 0.05;
    const int b = static_cast<int>(m.vertices.size());
    m.vertices.push_back(c);
    m.vertices.push_back(c + V(U(rng), U(rng), U(rng)) * s);
    const V third = i % 3 == 1 ? V(c + (m.vertices[b + 1] - c) * 0.5 + V(0, 0, 1e-3)) : V(c + V(U(rng), U(rng), U(rng)) * s);
    m.vertices.push_back(third);
    m.triangles.push_back({b, b + 1, b + 2});
  }
  const AabbTree tree(m.vertices, m.triangles);
  auto brute = [&](const V& p, double cap2) {
    std::pair<double, int> best{cap2, -1};
    for (std::size_t t = 0; t < m.triangles.size(); ++t) {
      const auto& tr = m.triangles[t];
      const double d2 = closestPointOnTriangle(p, m.vertices[tr[0]], m.vertices[tr[1]], m.vertices[tr[2]]).distance2;
      if (d2 < best.first || (d2 == best.first && best.second >= 0 && static_cast<int>(t) < best.second)) best = {d2, static_cast<int>(t)};
    }
    return best;
  };
  int ties = 0, doubles = 0, within = 0, beyond = 0, outside = 0, root = 0;
  for (int i = 0; i < 1500; ++i) {
    V p = o + V(U(rng) * 3.5 - 0.25, U(rng) * 3.5 - 0.25, U(rng) * 2.5 - 0.5);
    if (i % 4 == 0) p = o + V(std::round(U(rng) * 24) * 0.125, std::round(U(rng) * 24) * 0.125, -0.25);  // below vertices: ties
    if (i % 2 == 1) p = p.cast<float>().cast<double>();                                                  // a cloud's float point
    doubles += p != p.cast<float>().cast<double>();
    const double cap = i % 5 == 0 ? 0.2 : std::numeric_limits<double>::infinity();
    const auto [d2, t] = brute(p, std::isfinite(cap) ? cap * cap : cap);
    const int hint = static_cast<int>(U(rng) * static_cast<double>(m.triangles.size()));
    const NearestTriangle got = tree.nearest(p, cap, i % 3 == 0 ? -1 : hint);
    ASSERT_EQ(got.triangle, t) << "point " << i << " got d2 " << got.distance * got.distance << " want " << d2 << " hint " << hint << " p-o "
                               << (p - o).transpose() << " float? " << (p == p.cast<float>().cast<double>());
    // From a start (AabbTree::Start) over a box near p — p inside it or not, the nearest triangle
    // within the box's room about p or beyond it, the box small or the whole mesh: the same answer.
    const V c = p + V(U(rng) - 0.5, U(rng) - 0.5, U(rng) - 0.5) * 0.3;
    const double h = i % 50 == 0 ? 10.0 : 0.02 + U(rng) * 0.4;
    const AabbTree::Start start = tree.start(c.array() - h, c.array() + h);
    const NearestTriangle from = tree.nearest(p, cap, i % 3 == 0 ? -1 : hint, &start);
    ASSERT_EQ(from.triangle, t) << "point " << i << " from a start, half side " << h;
    if (t >= 0) {
      EXPECT_EQ(from.distance, std::sqrt(d2)) << "point " << i << " from a start";
    }
    double room = std::numeric_limits<double>::infinity();
    for (int k = 0; k < 3; ++k) room = std::min({room, p[k] - (c[k] - h), c[k] + h - p[k]});
    if (!start.useful) {
      ++root;
    } else if (!(room > 0)) {
      ++outside;
    } else {
      ++(d2 < room * room ? within : beyond);
    }
    if (t >= 0) {
      EXPECT_EQ(got.distance, std::sqrt(d2)) << "point " << i;
      int equal = 0;
      for (const auto& tr : m.triangles) equal += closestPointOnTriangle(p, m.vertices[tr[0]], m.vertices[tr[1]], m.vertices[tr[2]]).distance2 == d2;
      ties += equal > 1;
    }
  }
  EXPECT_GT(ties, 100);     // the tie rule was exercised
  EXPECT_GT(doubles, 300);  // and points off the float grid
  // and every way a start is taken: the answer within its box, beyond it (the root then), p
  // outside the box, a box no deeper than the root
  EXPECT_GT(within, 100);
  EXPECT_GT(beyond, 100);
  EXPECT_GT(outside, 100);
  EXPECT_GT(root, 5);
  // Beyond the float range no float bound holds: still brute force's answer, not a pruned one.
  for (const V& far : {V(1e39, 0, 0), V(o.x(), -3e39, o.z()), V(o.x(), o.y(), 1e100)}) {
    const auto [d2, t] = brute(far, std::numeric_limits<double>::infinity());
    const NearestTriangle got = tree.nearest(far, std::numeric_limits<double>::infinity(), 5);
    EXPECT_EQ(got.triangle, t) << far.transpose();
    EXPECT_EQ(got.distance, std::sqrt(d2)) << far.transpose();
  }
}

// The answer is the same to the bit however the cloud is cut into chunks and threads (ties go to
// the lower triangle index, not to whichever the traversal met first): a height field of right
// triangles has many exact ties along the shared diagonals and edges.
TEST(C2M, ChunksAndThreadsDoNotChangeTheAnswer) {
  TriangleMesh m;
  const int n = 40;
  for (int y = 0; y <= n; ++y)
    for (int x = 0; x <= n; ++x) m.vertices.emplace_back(x * 0.25, y * 0.25, 0.1 * std::sin(x * 0.7) * std::cos(y * 0.4));
  for (int y = 0; y < n; ++y)
    for (int x = 0; x < n; ++x) {
      const int a = y * (n + 1) + x, b = a + 1, c = a + n + 2, d = a + n + 1;
      m.triangles.push_back({a, b, c});
      m.triangles.push_back({a, c, d});
    }
  const AabbTree tree(m.vertices, m.triangles);
  const PseudoNormals normals(m.vertices, m.triangles);
  std::mt19937 rng(5);
  std::uniform_real_distribution<float> U(-1, 11);
  std::vector<Eigen::Vector3f> pts;
  for (int i = 0; i < 5000; ++i) pts.emplace_back(U(rng), U(rng), U(rng) * 0.1f - 0.5f);
  for (int i = 0; i < 200; ++i) pts.emplace_back(std::round(U(rng) * 4) / 4, std::round(U(rng) * 4) / 4, 0.5f);  // above vertices: ties
  pts[17] = Eigen::Vector3f(std::nanf(""), 0, 0);
  C2MOptions o;
  const std::vector<float> ref = cloudToMeshDistances(pts, tree, o, &normals);
  for (const auto& [chunk, threads] : std::vector<std::pair<std::size_t, int>>{{97, 1}, {97, 3}, {1, 2}, {100000, 1}}) {
    C2MOptions c;
    c.chunk_points = chunk;
    c.threads = threads;
    std::vector<std::pair<std::size_t, std::size_t>> calls;
    c.progress = [&](std::size_t done, std::size_t total) { calls.emplace_back(done, total); };
    const std::vector<float> d = cloudToMeshDistances(pts, tree, c, &normals);
    // From scratch (the mesh prepared while the first chunk is ordered): the same again, and its
    // reference the same mesh's.
    const C2MResult whole = cloudToMesh(pts, m.vertices, m.triangles, c);
    ASSERT_TRUE(whole.reference.normals);
    EXPECT_TRUE(whole.reference.normals->closed() == normals.closed() && whole.reference.tree.triangles() == tree.triangles());
    ASSERT_EQ(d.size(), ref.size());
    ASSERT_EQ(whole.distances.size(), ref.size());
    for (std::size_t i = 0; i < d.size(); ++i) {
      if (std::isnan(ref[i])) {
        EXPECT_TRUE(std::isnan(d[i]) && std::isnan(whole.distances[i])) << i;
      } else {
        EXPECT_EQ(d[i], ref[i]) << "point " << i << ", chunks of " << chunk << ", " << threads << " threads";
        EXPECT_EQ(whole.distances[i], ref[i]) << "point " << i << ", from scratch, chunks of " << chunk << ", " << threads << " threads";
      }
    }
    ASSERT_EQ(calls.size(), 2 * ((pts.size() + chunk - 1) / chunk));  // both calls'
    calls.resize(calls.size() / 2);
    for (std::size_t k = 0; k < calls.size(); ++k) {
      EXPECT_EQ(calls[k].second, pts.size());
      if (k > 0) {
        EXPECT_GT(calls[k].first, calls[k - 1].first);
      }
    }
    EXPECT_EQ(calls.back().first, pts.size());
  }
  EXPECT_TRUE(std::isnan(ref[17]));
}

// Table 1's share within a distance is of all points: a point without a distance (NaN, beyond the
// cap) is never within, so a cloud with a fifth of its points invalid has at most 80 % within.
TEST(C2M, TheShareWithinIsOfAllPoints) {
  const std::vector<float> d = {0.01f, -0.02f, 0.03f, 0.04f, std::nanf("")};
  const C2MStats s = c2mStatistics(d, {0.05, 0.025});
  EXPECT_EQ(s.points, 5u);
  EXPECT_EQ(s.measured, 4u);
  EXPECT_DOUBLE_EQ(s.within[0].share, 0.8);
  EXPECT_DOUBLE_EQ(s.within[1].share, 0.4);
  EXPECT_EQ(s.within[1].count, 2u);
  EXPECT_NEAR(s.within[1].mean, 0.015, 1e-9);
}

// The median and the percentiles by selection are the sorted array's, exactly.
TEST(C2M, StatisticsBySelectionEqualTheSortedOnes) {
  std::mt19937 rng(9);
  std::lognormal_distribution<float> L(-3, 1);
  for (std::size_t n : {1u, 2u, 3u, 10u, 101u, 20000u}) {
    std::vector<float> d;
    for (std::size_t i = 0; i < n; ++i) d.push_back(i % 3 ? L(rng) : -L(rng));
    d.push_back(std::nanf(""));
    const C2MStats s = c2mStatistics(d);
    std::vector<double> a;
    for (float v : d)
      if (std::isfinite(v)) a.push_back(std::abs(v));
    std::sort(a.begin(), a.end());
    auto pct = [&](double p) {
      const double pos = p / 100.0 * static_cast<double>(a.size() - 1);
      const std::size_t lo = static_cast<std::size_t>(pos), hi = std::min(lo + 1, a.size() - 1);
      return a[lo] + (a[hi] - a[lo]) * (pos - static_cast<double>(lo));
    };
    EXPECT_EQ(s.measured, n);
    EXPECT_EQ(s.invalid, 1u);
    EXPECT_EQ(s.median_abs, pct(50)) << n;
    EXPECT_EQ(s.p90, pct(90)) << n;
    EXPECT_EQ(s.p95, pct(95)) << n;
    EXPECT_EQ(s.p99, pct(99)) << n;
    EXPECT_EQ(s.max_abs, a.back());
    std::size_t in_bins = 0;
    for (std::size_t c : s.histogram) in_bins += c;
    EXPECT_EQ(in_bins, n);
  }
}

// A prism: the polygon (counter-clockwise in x-y, star-shaped from vertex `fan`) from z = 0 to h,
// closed and oriented outwards.
TriangleMesh prism(const std::vector<Eigen::Vector2d>& poly, int fan, double h) {
  TriangleMesh m;
  const int n = static_cast<int>(poly.size());
  for (const auto& p : poly) m.vertices.emplace_back(p.x(), p.y(), 0);
  for (const auto& p : poly) m.vertices.emplace_back(p.x(), p.y(), h);
  for (int k = 1; k + 1 < n; ++k) {
    const int a = fan, b = (fan + k) % n, c = (fan + k + 1) % n;
    m.triangles.push_back({a, c, b});              // bottom, facing down
    m.triangles.push_back({n + a, n + b, n + c});  // top, facing up
  }
  for (int i = 0; i < n; ++i) {
    const int j = (i + 1) % n;
    m.triangles.push_back({i, j, n + j});
    m.triangles.push_back({i, n + j, n + i});
  }
  return m;
}

bool insidePolygon(const std::vector<Eigen::Vector2d>& poly, double x, double y) {
  bool in = false;
  for (std::size_t i = 0, j = poly.size() - 1; i < poly.size(); j = i++)
    if ((poly[i].y() > y) != (poly[j].y() > y) && x < (poly[j].x() - poly[i].x()) * (y - poly[i].y()) / (poly[j].y() - poly[i].y()) + poly[i].x())
      in = !in;
  return in;
}

TEST(PseudoNormals, ClosedOpenWeldedAndMisorientedMeshes) {
  const TriangleMesh cube = unitCube();
  const PseudoNormals closed(cube.vertices, cube.triangles);
  EXPECT_TRUE(closed.closed());
  EXPECT_EQ(closed.edges(), 18u);
  EXPECT_EQ(closed.vertices(), 8u);
  // One vertex copy per triangle (as many PLY exports store it): welded back, still closed.
  TriangleMesh soup;
  for (const auto& t : cube.triangles) {
    const int b = static_cast<int>(soup.vertices.size());
    for (int k : t) soup.vertices.push_back(cube.vertices[static_cast<std::size_t>(k)]);
    soup.triangles.push_back({b, b + 1, b + 2});
  }
  EXPECT_TRUE(PseudoNormals(soup.vertices, soup.triangles).closed());
  // The top face taken away: its 4 rim edges and 4 corners are open.
  TriangleMesh open = cube;
  open.triangles.erase(open.triangles.begin() + 2, open.triangles.begin() + 4);
  const PseudoNormals o(open.vertices, open.triangles);
  EXPECT_FALSE(o.closed());
  EXPECT_EQ(o.openEdges(), 4u);  // the rim (the removed face's diagonal is gone with it)
  EXPECT_EQ(o.openVertices(), 4u);
  // One triangle turned over: its three edges are not consistently oriented.
  TriangleMesh flipped = cube;
  std::swap(flipped.triangles[0][1], flipped.triangles[0][2]);
  const PseudoNormals f(flipped.vertices, flipped.triangles);
  EXPECT_EQ(f.openEdges(), 3u);
  EXPECT_EQ(f.openVertices(), 3u);
  // Two cubes touching at one corner: the shared vertex is two fans, open; every edge is closed.
  TriangleMesh two = cube;
  for (const auto& v : cube.vertices) two.vertices.push_back(v + V(1, 1, 1));
  for (const auto& t : cube.triangles) two.triangles.push_back({t[0] + 8, t[1] + 8, t[2] + 8});
  const PseudoNormals bowtie(two.vertices, two.triangles);
  EXPECT_EQ(bowtie.openEdges(), 0u);
  EXPECT_EQ(bowtie.openVertices(), 1u);
}

// A vertex's pseudo-normal is formed when asked for, by walking its fan: a cone over a 48-gon
// (48 faces at the apex and at the base's centre, more than the walk keeps without a heap): the
// angle-weighted sum of the faces' normals, to the bit, from whichever face the walk starts, and
// the points just above and below the apex signed right.
TEST(PseudoNormals, VertexNormalsFromTheirFans) {
  TriangleMesh m;
  const int n = 48;
  m.vertices.emplace_back(0, 0, 1);  // the apex
  m.vertices.emplace_back(0, 0, 0);  // the base's centre
  for (int i = 0; i < n; ++i) m.vertices.emplace_back(std::cos(2 * M_PI * i / n), std::sin(2 * M_PI * i / n), 0);
  for (int i = 0; i < n; ++i) {
    const int a = 2 + i, b = 2 + (i + 1) % n;
    m.triangles.push_back({0, a, b});  // the side: the apex is corner A
    m.triangles.push_back({1, b, a});  // the base, facing down
  }
  const PseudoNormals normals(m.vertices, m.triangles);
  ASSERT_TRUE(normals.closed());
  V want = V::Zero();  // faces in ascending order, as the constructor once summed them
  for (std::size_t f = 0; f < m.triangles.size(); f += 2) {
    const V &p = m.vertices[0], &a = m.vertices[static_cast<std::size_t>(m.triangles[f][1])],
            &b = m.vertices[static_cast<std::size_t>(m.triangles[f][2])];
    const V u = (a - p).normalized(), w = (b - p).normalized();
    want += std::acos(std::clamp(u.dot(w), -1.0, 1.0)) * (a - p).cross(b - p).normalized();
  }
  for (int f : {0, 2, 40, 94}) EXPECT_EQ(normals.at(f, TriangleRegion::VertexA), want) << "from face " << f;
  EXPECT_GT(want.z(), 0);
  EXPECT_NEAR(want.x(), 0, 1e-12);
  EXPECT_LT(normals.at(1, TriangleRegion::VertexA).z(), 0);  // the base's centre: straight down
  const std::vector<Eigen::Vector3f> pts = {{0, 0, 1.001f}, {0, 0, 0.999f}, {0, 0, -0.001f}, {0, 0, 0.001f}};
  const AabbTree tree(m.vertices, m.triangles);
  const std::vector<float> d = cloudToMeshDistances(pts, tree, C2MOptions(), &normals);
  EXPECT_GT(d[0], 0);  // above the apex: outside
  EXPECT_LT(d[1], 0);  // just below it: inside
  EXPECT_GT(d[2], 0);  // below the base
  EXPECT_LT(d[3], 0);  // just above the base's centre: inside
}

// Points just outside sharp convex edges and corners and just inside sharp concave ones, in the
// directions where the nearest triangle's normal can point the wrong way: the pseudo-normal signs
// every one right, the face normal does not.
TEST(C2M, PseudoNormalSignsAreRightAtSharpEdgesAndCorners) {
  const double h = 1.0;
  const std::vector<std::vector<Eigen::Vector2d>> shapes = {
      {{0, 0}, {1, 0}, {0.5, 3}},                                      // a knife edge at (0.5, 3): 19 deg
      {{0, 0}, {2, 0}, {2, 2}, {1.1, 2}, {1, 0.3}, {0.9, 2}, {0, 2}},  // a narrow notch down to (1, 0.3)
  };
  const std::vector<int> fans = {0, 4};
  std::size_t points = 0, wrong_pseudo = 0, wrong_face = 0;
  for (std::size_t s = 0; s < shapes.size(); ++s) {
    const auto& poly = shapes[s];
    const TriangleMesh m = prism(poly, fans[s], h);
    const AabbTree tree(m.vertices, m.triangles);
    const PseudoNormals normals(m.vertices, m.triangles);
    ASSERT_TRUE(normals.closed());
    std::vector<Eigen::Vector3f> pts;
    const int n = static_cast<int>(poly.size());
    for (int i = 0; i < n; ++i) {
      const Eigen::Vector2d p = poly[static_cast<std::size_t>(i)], a = poly[static_cast<std::size_t>((i + n - 1) % n)],
                            b = poly[static_cast<std::size_t>((i + 1) % n)];
      // Outward normals of the two walls at this vertical edge.
      const Eigen::Vector2d d1 = (p - a).normalized(), d2 = (b - p).normalized();
      const Eigen::Vector2d n1(d1.y(), -d1.x()), n2(d2.y(), -d2.x());
      const bool convex = d1.x() * d2.y() - d1.y() * d2.x() > 0;
      for (int k = 0; k <= 20; ++k) {  // across the edge's normal cone, outside a convex edge, inside a concave one
        const double t = k / 20.0;
        const Eigen::Vector2d dir = ((1 - t) * n1 + t * n2).normalized() * (convex ? 1.0 : -1.0);
        for (double z : {0.5 * h, h, 0.0}) {  // the edge's middle, its top and bottom corners
          for (double up : {0.0, 0.5, 1.0}) {
            if (z == 0.5 * h && up > 0) continue;
            const double e = 1e-3, dz = z == h ? up : z == 0 ? -up : 0;
            const Eigen::Vector3d q = Eigen::Vector3d(p.x() + e * dir.x(), p.y() + e * dir.y(), z + e * dz);
            pts.emplace_back(q.cast<float>());
          }
        }
      }
    }
    // And a cloud around the whole shape.
    std::mt19937 rng(static_cast<unsigned>(11 + s));
    std::uniform_real_distribution<double> U(-0.5, 3.5), Z(-0.5, 1.5);
    for (int i = 0; i < 3000; ++i) pts.emplace_back(static_cast<float>(U(rng)), static_cast<float>(U(rng)), static_cast<float>(Z(rng)));
    C2MOptions o;
    const std::vector<float> pseudo = cloudToMeshDistances(pts, tree, o, &normals);
    o.sign = C2MSign::Face;
    const std::vector<float> face = cloudToMeshDistances(pts, tree, o);
    for (std::size_t i = 0; i < pts.size(); ++i) {
      const Eigen::Vector3d q = pts[i].cast<double>();
      const bool inside = q.z() > 0 && q.z() < h && insidePolygon(poly, q.x(), q.y());
      if (std::abs(pseudo[i]) < 1e-6) continue;  // on the surface: no side
      ++points;
      EXPECT_NEAR(std::abs(pseudo[i]), std::abs(face[i]), 1e-12);
      if ((pseudo[i] < 0) != inside) ++wrong_pseudo;
      if ((face[i] < 0) != inside) ++wrong_face;
    }
  }
  std::printf("signed against the truth on %zu points: pseudo-normal %zu wrong, face normal %zu wrong\n", points, wrong_pseudo, wrong_face);
  EXPECT_EQ(wrong_pseudo, 0u) << "of " << points << " points";
  EXPECT_GT(wrong_face, 10u) << "the face normal is wrong at sharp edges: else these points test nothing";
}

TEST(C2M, TableOneBlockOnKnownNoise) {
  // Points on the plane z = 0 with Gaussian noise sigma = 0.1 along z.
  TriangleMesh m;
  m.vertices = {V(-100, -100, 0), V(100, -100, 0), V(100, 100, 0), V(-100, 100, 0)};
  m.triangles = {{0, 1, 2}, {0, 2, 3}};
  const AabbTree tree(m.vertices, m.triangles);
  std::mt19937 rng(5);
  std::normal_distribution<double> N(0, 0.1);
  std::uniform_real_distribution<double> U(-50, 50);
  std::vector<Eigen::Vector3f> pts;
  for (int i = 0; i < 200000; ++i) pts.emplace_back(static_cast<float>(U(rng)), static_cast<float>(U(rng)), static_cast<float>(N(rng)));
  pts.emplace_back(std::nanf(""), 0.f, 0.f);  // a NaN point is counted as invalid, not as zero
  const PseudoNormals normals(m.vertices, m.triangles);
  const C2MStats s = c2mStatistics(cloudToMeshDistances(pts, tree, C2MOptions(), &normals), {0.1, 0.2, 0.5});
  EXPECT_EQ(s.invalid, 1u);
  EXPECT_NEAR(s.within[0].share, 0.6827, 0.004);  // within one sigma
  EXPECT_NEAR(s.within[1].share, 0.9545, 0.003);
  EXPECT_NEAR(s.within[2].share, 1.0, 0.001);
  // Mean |d| of a normal variable truncated to one sigma: sigma (phi(0) - phi(1)) / (Phi(1) - 1/2).
  EXPECT_NEAR(s.within[0].mean, 0.1 * (0.398942 - 0.241971) / 0.341345, 0.0005);
  EXPECT_NEAR(s.mean_abs, 0.1 * std::sqrt(2 / M_PI), 0.0005);
  EXPECT_NEAR(s.rmse, 0.1, 0.0005);
  EXPECT_NEAR(s.mean_signed, 0.0, 0.001);
  std::size_t total = 0;
  for (auto c : s.histogram) total += c;
  EXPECT_EQ(total, s.measured);
}

TEST(MeshIo, VispCastleModelsLoad) {
  const std::string dir = "/usr/share/visp-images-data/ViSP-images/mbt-depth/Castle-simu/Models";
  if (!std::filesystem::exists(dir)) GTEST_SKIP() << "visp-images-data is not installed";
  // chateau.cao has no geometry of its own: it loads chateau_parts/chateau_floor.cao (6 points, a
  // hexagon "floor") and chateau_tower.cao (8 points, four quads tower_front/left/right/back).
  const PolygonModel cao = readCao(dir + "/chateau.cao");
  ASSERT_EQ(cao.vertices.size(), 14u);
  ASSERT_EQ(cao.faces.size(), 5u);
  std::vector<std::string> names;
  for (const auto& f : cao.faces) names.push_back(f.name);
  EXPECT_EQ(names, (std::vector<std::string>{"floor", "tower_front", "tower_left", "tower_right", "tower_back"}));
  EXPECT_EQ(cao.faces[0].vertices.size(), 6u);
  // The included file's indices are its own: tower_back is its points 7 6 4 5, i.e. 13 12 10 11 here.
  ASSERT_EQ(cao.faces[4].vertices.size(), 4u);
  EXPECT_LT((cao.vertices[static_cast<std::size_t>(cao.faces[4].vertices[0])] - Vec3(0.04, 0.17876, -0.043)).norm(), 1e-12);
  EXPECT_LT((cao.vertices[static_cast<std::size_t>(cao.faces[4].vertices[3])] - Vec3(-0.043, 0.17876, -0.043)).norm(), 1e-12);
  EXPECT_LT((cao.vertices[2] - Vec3(-0.03996, 0.08069, -0.04330)).norm(), 1e-12);
  const TriangleMesh m = readMesh(dir + "/chateau.cao");
  EXPECT_EQ(m.triangles.size(), 4u + 4 * 2u);  // the hexagon in 4 triangles, each quad in 2
  double area = 0;
  for (const auto& t : m.triangles)
    area += (m.vertices[static_cast<std::size_t>(t[1])] - m.vertices[static_cast<std::size_t>(t[0])])
                .cross(m.vertices[static_cast<std::size_t>(t[2])] - m.vertices[static_cast<std::size_t>(t[0])])
                .norm() /
            2;
  EXPECT_NEAR(area, 0.0405123854,
              1e-7);  // (the hexagon is not quite flat: 5e-9 with another split) the five polygons' areas, summed from the file's coordinates
  const TriangleMesh w = readMesh(dir + "/chateau.wrl");
  EXPECT_GT(w.triangles.size(), 10u);
}

std::string write(const std::string& name, const std::string& text) { return writeText(scratchDir("meshio"), name, text); }

TEST(MeshIo, BadModelsNameFileAndLine) {
  const std::string head = "V1\n4\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n0\n0\n";
  EXPECT_NE(errorOf([&] { readCao(write("a.cao", head + "1\n2 0 1\n0\n0\n")); }).find("a.cao:10: a face has at least three points"),
            std::string::npos);
  EXPECT_NE(errorOf([&] { readCao(write("b.cao", head + "1\n4 0 1 2 3 colour=red blah\n0\n0\n")); }).find("b.cao:10: unknown keyword 'blah'"),
            std::string::npos);
  EXPECT_NE(errorOf([&] { readCao(write("c.cao", head + "1\n3 0 1 7\n0\n0\n")); }).find("index 7 is out of range"), std::string::npos);
  EXPECT_NE(errorOf([&] { readCao(write("d.cao", "V2\n")); }).find("starts with 'V1'"), std::string::npos);
  // A non-planar quad is refused by the triangulation.
  const std::string bent = "V1\n4\n0 0 0\n1 0 0\n1 1 0.8\n0 1 0\n0\n0\n1\n4 0 1 2 3 name=bent\n0\n0\n";
  EXPECT_NE(errorOf([&] { readMesh(write("e.cao", bent)); }).find("(bent) is not planar"), std::string::npos);
  // Truncated PLY and an empty mesh.
  EXPECT_NE(
      errorOf([&] {
        readPlyMesh(write("t.ply",
                          "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\nend_header\n0 0 0\n1 0\n"));
      }).find("truncated"),
      std::string::npos);
  EXPECT_NE(errorOf([&] { readMesh(write("empty.obj", "v 0 0 0\n")); }).find("no faces"), std::string::npos);
  // A degenerate triangle is left out of the tree (and counted), not a source of zero distances.
  const TriangleMesh deg = readMesh(write("deg.obj", "v 0 0 0\nv 1 0 0\nv 2 0 0\nv 0 1 0\nf 1 2 3\nf 1 2 4\n"));
  const AabbTree tree(deg.vertices, deg.triangles);
  EXPECT_EQ(tree.degenerate(), 1u);
  EXPECT_EQ(tree.triangles(), 1u);
}

TEST(MeshIo, ObjAndWrlPolygonsTriangulated) {
  // An L-shaped hexagon (non-convex) becomes four triangles covering its area (3 unit squares).
  const TriangleMesh l = readMesh(write("l.obj", "v 0 0 0\nv 2 0 0\nv 2 1 0\nv 1 1 0\nv 1 2 0\nv 0 2 0\nf 1 2 3 4 5 6\n"));
  ASSERT_EQ(l.triangles.size(), 4u);
  double area = 0;
  for (const auto& t : l.triangles) area += 0.5 * (l.vertices[t[1]] - l.vertices[t[0]]).cross(l.vertices[t[2]] - l.vertices[t[0]]).norm();
  EXPECT_NEAR(area, 3.0, 1e-12);
  const TriangleMesh w = readMesh(write(
      "q.wrl",
      "#VRML V2.0 utf8\nShape { geometry IndexedFaceSet { coord Coordinate { point [0 0 0, 1 0 0, 1 1 0, 0 1 0] }\n coordIndex [0, 1, 2, 3, -1] } }\n"));
  EXPECT_EQ(w.triangles.size(), 2u);
}

}  // namespace
}  // namespace bench

namespace bench {
namespace {

TEST(C2M, AgreesWithCloudCompare) {
  if (!programAvailable("CloudCompare")) GTEST_SKIP() << "CloudCompare is not installed (Debian package cloudcompare)";
  const std::string d = scratchDir("c2m-cc");
  const TriangleMesh cube = unitCube();
  writePly(d + "/mesh.ply", cube);
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> U(-0.5, 1.5);
  PointCloud cloud;
  for (int i = 0; i < 2000; ++i) cloud.points.emplace_back(static_cast<float>(U(rng)), static_cast<float>(U(rng)), static_cast<float>(U(rng)));
  writePly(d + "/cloud.ply", cloud);
  setenv("QT_QPA_PLATFORM", "offscreen", 1);
  const int rc = runCommand({"CloudCompare", "-SILENT", "-AUTO_SAVE", "OFF", "-C_EXPORT_FMT", "PLY", "-PLY_EXPORT_FMT", "BINARY_LE", "-O",
                             d + "/cloud.ply", "-O", d + "/mesh.ply", "-C2M_DIST", "-SAVE_CLOUDS", "FILE", d + "/cc.ply"},
                            d + "/cc.log");
  ASSERT_EQ(rc, 0) << readFile(d + "/cc.log");
  const PointCloud cc = readPlyCloud(d + "/cc.ply");
  ASSERT_EQ(cc.size(), cloud.size());
  ASSERT_FALSE(cc.scalars.empty());
  const AabbTree tree(cube.vertices, cube.triangles);
  const PseudoNormals normals(cube.vertices, cube.triangles);
  const std::vector<float> ours = cloudToMeshDistances(cloud.points, tree, C2MOptions(), &normals);
  double worst = 0;
  for (std::size_t i = 0; i < ours.size(); ++i) worst = std::max(worst, static_cast<double>(std::abs(ours[i] - cc.scalars[0].second[i])));
  EXPECT_LT(worst, 1e-5) << "largest per-point difference to CloudCompare's signed C2M";
}

}  // namespace
}  // namespace bench
