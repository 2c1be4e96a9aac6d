#include "src/model/tin2poly.h"

#include "src/util/error.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <queue>
#include <sstream>

namespace bench {
namespace {

std::pair<int, int> key(int a, int b) { return {std::min(a, b), std::max(a, b)}; }

// Signed area of a loop projected on the plane with normal n.
double loopArea(const std::vector<Vec3>& v, const std::vector<int>& loop, const Vec3& n) {
  Vec3 s = Vec3::Zero();
  for (std::size_t i = 0; i < loop.size(); ++i)
    s += v[static_cast<std::size_t>(loop[i])].cross(v[static_cast<std::size_t>(loop[(i + 1) % loop.size()])]);
  return 0.5 * s.dot(n);
}

std::vector<int> dropCollinear(const std::vector<Vec3>& v, std::vector<int> loop, double tol) {
  bool changed = true;
  while (changed && loop.size() > 3) {
    changed = false;
    for (std::size_t i = 0; i < loop.size() && loop.size() > 3; ++i) {
      const Vec3& a = v[static_cast<std::size_t>(loop[(i + loop.size() - 1) % loop.size()])];
      const Vec3& b = v[static_cast<std::size_t>(loop[i])];
      const Vec3& c = v[static_cast<std::size_t>(loop[(i + 1) % loop.size()])];
      const double scale = std::max((c - a).squaredNorm(), 1e-300);
      if ((b - a).cross(c - b).squaredNorm() <= tol * scale * scale) {
        loop.erase(loop.begin() + static_cast<long>(i));
        changed = true;
      }
    }
  }
  return loop;
}

}  // namespace

void TinToPolyOptions::validate() const {
  if (!(angle_tol_deg > 0 && angle_tol_deg <= 90))
    throw Error("angle: the tolerance between parallel normals must be in (0, 90] degrees, not " + std::to_string(angle_tol_deg));
  if (!(collinear_tol >= 0 && collinear_tol < 1)) throw Error("collinear tolerance must be in [0, 1)");
}

TinToPolyResult tinToPolygons(const TriangleMesh& mesh, const TinToPolyOptions& o) {
  o.validate();
  TinToPolyResult r;
  r.vertices = mesh.vertices;
  const std::size_t nt = mesh.triangles.size();
  std::vector<Vec3> normal(nt);
  std::vector<char> valid(nt, 1);
  std::map<std::pair<int, int>, std::vector<int>> edge_tris;
  for (std::size_t t = 0; t < nt; ++t) {
    const auto& tr = mesh.triangles[t];
    const Vec3 n = (mesh.vertices[static_cast<std::size_t>(tr[1])] - mesh.vertices[static_cast<std::size_t>(tr[0])])
                       .cross(mesh.vertices[static_cast<std::size_t>(tr[2])] - mesh.vertices[static_cast<std::size_t>(tr[0])]);
    if (!(n.norm() > 0)) {
      valid[t] = 0;  // degenerate: belongs to no face
      continue;
    }
    normal[t] = n.normalized();
    for (int k = 0; k < 3; ++k)
      edge_tris[key(tr[static_cast<std::size_t>(k)], tr[static_cast<std::size_t>((k + 1) % 3)])].push_back(static_cast<int>(t));
  }
  if (std::find(valid.begin(), valid.end(), 1) == valid.end())
    throw Error("the mesh has no proper triangle (" + std::to_string(nt) + " triangles, all degenerate: zero area)");
  const double cos_tol = std::cos(o.angle_tol_deg * M_PI / 180.0);
  std::vector<int> region(nt, -1);
  for (std::size_t seed = 0; seed < nt; ++seed) {
    if (!valid[seed] || region[seed] >= 0) continue;
    const int id = static_cast<int>(r.faces.size());
    r.faces.emplace_back();
    PolygonFace& face = r.faces.back();
    face.normal = normal[seed];
    std::vector<int> members;
    std::queue<int> q;  // breadth-first, no recursion
    q.push(static_cast<int>(seed));
    region[seed] = id;
    while (!q.empty()) {
      const int t = q.front();
      q.pop();
      members.push_back(t);
      const auto& tr = mesh.triangles[static_cast<std::size_t>(t)];
      for (int k = 0; k < 3; ++k)
        for (int u : edge_tris[key(tr[static_cast<std::size_t>(k)], tr[static_cast<std::size_t>((k + 1) % 3)])]) {
          if (region[static_cast<std::size_t>(u)] >= 0 || !valid[static_cast<std::size_t>(u)]) continue;
          if (normal[static_cast<std::size_t>(u)].dot(face.normal) < cos_tol) continue;
          region[static_cast<std::size_t>(u)] = id;
          q.push(u);
        }
    }
    face.triangles = members.size();
    // Outline: directed edges (in the triangles' winding) whose undirected edge is used once here.
    std::map<std::pair<int, int>, int> uses;
    for (int t : members) {
      const auto& tr = mesh.triangles[static_cast<std::size_t>(t)];
      for (int k = 0; k < 3; ++k) ++uses[key(tr[static_cast<std::size_t>(k)], tr[static_cast<std::size_t>((k + 1) % 3)])];
    }
    std::multimap<int, int> next;  // start -> end
    for (int t : members) {
      const auto& tr = mesh.triangles[static_cast<std::size_t>(t)];
      for (int k = 0; k < 3; ++k) {
        const int a = tr[static_cast<std::size_t>(k)], b = tr[static_cast<std::size_t>((k + 1) % 3)];
        if (uses[key(a, b)] == 1) next.emplace(a, b);
      }
    }
    std::vector<std::vector<int>> loops;
    while (!next.empty()) {
      std::vector<int> loop;
      auto it = next.begin();
      const int start = it->first;
      int cur = start;
      while (true) {
        auto e = next.find(cur);
        if (e == next.end()) break;  // open chain (non-manifold input): stop here
        loop.push_back(cur);
        cur = e->second;
        next.erase(e);
        if (cur == start) break;
      }
      if (loop.size() >= 3) loops.push_back(dropCollinear(r.vertices, loop, o.collinear_tol));
    }
    // The loop with the largest area is the outline; the others are holes.
    std::size_t outer = 0;
    for (std::size_t k = 1; k < loops.size(); ++k)
      if (std::abs(loopArea(r.vertices, loops[k], face.normal)) > std::abs(loopArea(r.vertices, loops[outer], face.normal))) outer = k;
    if (loops.empty()) continue;
    face.outer = loops[outer];
    for (std::size_t k = 0; k < loops.size(); ++k)
      if (k != outer) face.holes.push_back(loops[k]);
  }
  r.faces.erase(std::remove_if(r.faces.begin(), r.faces.end(), [](const PolygonFace& f) { return f.outer.size() < 3; }), r.faces.end());
  return r;
}

PolygonModel toPolygonModel(const TinToPolyResult& r) {
  PolygonModel m;
  m.vertices = r.vertices;
  for (std::size_t f = 0; f < r.faces.size(); ++f) {
    Polygon3 p;
    p.name = "face" + std::to_string(f);
    p.vertices = r.faces[f].outer;
    for (const auto& hole : r.faces[f].holes) {
      // Bridge from the outer vertex nearest to the hole's first vertex: ... o, h0 .. hk, h0, o ...
      std::size_t best = 0;
      double bd = 1e300;
      for (std::size_t i = 0; i < p.vertices.size(); ++i) {
        const double d = (m.vertices[static_cast<std::size_t>(p.vertices[i])] - m.vertices[static_cast<std::size_t>(hole[0])]).squaredNorm();
        if (d < bd) {
          bd = d;
          best = i;
        }
      }
      std::vector<int> ins(hole.begin(), hole.end());
      ins.push_back(hole[0]);
      ins.push_back(p.vertices[best]);
      p.vertices.insert(p.vertices.begin() + static_cast<long>(best) + 1, ins.begin(), ins.end());
    }
    m.faces.push_back(p);
  }
  return m;
}

std::string formatCao(const PolygonModel& m) {
  std::ostringstream o;
  o.precision(9);
  o << "V1\n# written by bench model tin2poly\n# 3D points\n" << m.vertices.size() << "\n";
  for (const Vec3& v : m.vertices) o << v.x() << " " << v.y() << " " << v.z() << "\n";
  o << "# 3D lines\n0\n# Faces from 3D lines\n0\n# Faces from 3D points\n" << m.faces.size() << "\n";
  for (const auto& f : m.faces) {
    o << f.vertices.size();
    for (int i : f.vertices) o << " " << i;
    if (!f.name.empty()) o << " name=" << f.name;
    o << "\n";
  }
  o << "# 3D cylinders\n0\n# 3D circles\n0\n";
  return o.str();
}

std::string formatWrl(const PolygonModel& m) {
  std::ostringstream o;
  o.precision(9);
  o << "#VRML V2.0 utf8\n# written by bench model tin2poly\nShape {\n  geometry IndexedFaceSet {\n    coord Coordinate {\n      point [\n";
  for (const Vec3& v : m.vertices) o << "        " << v.x() << " " << v.y() << " " << v.z() << ",\n";
  o << "      ]\n    }\n    coordIndex [\n";
  for (const auto& f : m.faces) {
    o << "     ";
    for (int i : f.vertices) o << " " << i << ",";
    o << " -1,\n";
  }
  o << "    ]\n  }\n}\n";
  return o.str();
}

}  // namespace bench
