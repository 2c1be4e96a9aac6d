#include "src/io/mesh_io.h"

#include <Eigen/SVD>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "src/util/error.h"
#include "src/util/text.h"

namespace bench {
namespace {
namespace fs = std::filesystem;

// Lines of a file with comments ('#' to the end of the line) removed; empty lines dropped.
std::vector<std::pair<long, std::string>> records(const std::string& path) { return readLines(path, "model file", true, false); }

long integerOf(const std::string& s, const std::string& path, long line) {
  long long v;
  if (!parseLong(s, v) || v < -2147483647LL || v > 2147483647LL) throw fileError(path, line, "expected a whole number, found '" + clip(s) + "'");
  return static_cast<long>(v);
}

double numberOf(const std::string& s, const std::string& path, long line) {
  double v;
  if (!parseDouble(s, v) || !std::isfinite(v)) throw fileError(path, line, "expected a number, found '" + clip(s) + "'");
  return v;
}

// A model and everything it load()s: at most 16 deep and 256 files in all (an include graph that
// loads one file from many places grows exponentially with depth otherwise).
constexpr int kMaxCaoFiles = 256;

void readCaoInto(const std::string& path, PolygonModel& m, int depth, int& files) {
  if (depth > 16) throw fileError(path, 0, "load() nesting deeper than 16 (a cycle?)");
  if (++files > kMaxCaoFiles)
    throw fileError(path, 0, "the model load()s more than " + std::to_string(kMaxCaoFiles) + " files in all (the same files from many places?)");
  const auto rec = records(path);
  std::size_t k = 0;
  auto next = [&](const char* what) -> const std::pair<long, std::string>& {
    if (k >= rec.size()) throw fileError(path, 0, std::string("file ends before the ") + what);
    return rec[k++];
  };
  if (rec.empty() || rec[0].second != "V1") throw fileError(path, rec.empty() ? 0 : rec[0].first, "a CAO model starts with 'V1'");
  ++k;
  while (k < rec.size() && startsWith(rec[k].second, "load(")) {
    const std::string& l = rec[k].second;
    const auto a = l.find('"'), b = l.rfind('"');
    if (a == std::string::npos || b <= a) throw fileError(path, rec[k].first, "malformed load(\"file\") directive");
    const fs::path inc = fs::path(path).parent_path() / l.substr(a + 1, b - a - 1);
    if (!fs::exists(inc)) throw fileError(path, rec[k].first, "load(): '" + inc.string() + "' does not exist");
    readCaoInto(inc.string(), m, depth + 1, files);
    ++k;
  }
  const int base = static_cast<int>(m.vertices.size());
  const auto& np = next("number of points");
  const long n_points = integerOf(splitFields(np.second)[0], path, np.first);
  for (long i = 0; i < n_points; ++i) {
    const auto& r = next("points");
    const auto f = splitFields(r.second);
    if (f.size() < 3) throw fileError(path, r.first, "a point has three coordinates X Y Z");
    m.vertices.emplace_back(numberOf(f[0], path, r.first), numberOf(f[1], path, r.first), numberOf(f[2], path, r.first));
  }
  auto index = [&](const std::string& s, long line, long count, int offset) {
    const long v = integerOf(s, path, line);
    if (v < 0 || v >= count) throw fileError(path, line, "index " + s + " is out of range (0.." + std::to_string(count - 1) + ")");
    return static_cast<int>(v) + offset;
  };
  // 3D lines.
  const auto& nl = next("number of lines");
  const long n_lines = integerOf(splitFields(nl.second)[0], path, nl.first);
  std::vector<std::array<int, 2>> lines;
  for (long i = 0; i < n_lines; ++i) {
    const auto& r = next("lines");
    const auto f = splitFields(r.second);
    if (f.size() < 2) throw fileError(path, r.first, "a line has two point indices");
    lines.push_back({index(f[0], r.first, n_points, base), index(f[1], r.first, n_points, base)});
  }
  std::vector<char> line_used(lines.size(), 0);
  auto attrs = [](const std::vector<std::string>& f, std::size_t from) {
    std::string name;
    for (std::size_t i = from; i < f.size(); ++i)
      if (startsWith(f[i], "name="))
        name = f[i].substr(5);
      else if (f[i].find('=') == std::string::npos)
        return std::string("\x01") + f[i];  // unexpected token
    return name;
  };
  // Faces from lines: the lines chained end to start into a polygon.
  const auto& nfl = next("number of faces from lines");
  const long n_fl = integerOf(splitFields(nfl.second)[0], path, nfl.first);
  // One face record "n i1 .. in [name=...]": its line, fields and n, checked; and its name.
  struct FaceRecord {
    long line, n;
    std::vector<std::string> fields;
  };
  auto faceRecord = [&](const char* what, const std::string& items) {
    const auto& r = next(what);
    FaceRecord fr{r.first, 0, splitFields(r.second)};
    fr.n = fr.fields.empty() ? 0 : integerOf(fr.fields[0], path, r.first);
    if (fr.n < 3) throw fileError(path, r.first, "a face has at least three " + items + ", this one " + std::to_string(fr.n));
    if (static_cast<long>(fr.fields.size()) < fr.n + 1) throw fileError(path, r.first, "the face lists fewer " + items + " than it says");
    return fr;
  };
  auto addFace = [&](Polygon3& poly, const FaceRecord& fr) {
    const std::string a = attrs(fr.fields, static_cast<std::size_t>(fr.n + 1));
    if (!a.empty() && a[0] == '\x01') throw fileError(path, fr.line, "unknown keyword '" + a.substr(1) + "'");
    poly.name = a;
    m.faces.push_back(poly);
  };
  for (long i = 0; i < n_fl; ++i) {
    const FaceRecord fr = faceRecord("faces from lines", "lines");
    Polygon3 poly;
    for (long j = 0; j < fr.n; ++j) {
      const int li = index(fr.fields[static_cast<std::size_t>(j + 1)], fr.line, n_lines, 0);
      line_used[static_cast<std::size_t>(li)] = 1;
      const auto& L = lines[static_cast<std::size_t>(li)];
      if (poly.vertices.empty()) {
        poly.vertices = {L[0], L[1]};
      } else if (L[0] == poly.vertices.back()) {
        poly.vertices.push_back(L[1]);
      } else if (L[1] == poly.vertices.back()) {
        poly.vertices.push_back(L[0]);
      } else if (poly.vertices.size() == 2 && (L[0] == poly.vertices.front() || L[1] == poly.vertices.front())) {
        std::swap(poly.vertices[0], poly.vertices[1]);
        poly.vertices.push_back(L[0] == poly.vertices.back() ? L[1] : L[0]);
      } else {
        throw fileError(path, fr.line, "the face's lines do not form a chain");
      }
    }
    if (poly.vertices.size() > 1 && poly.vertices.front() == poly.vertices.back()) poly.vertices.pop_back();
    addFace(poly, fr);
  }
  // Faces from points.
  const auto& nfp = next("number of faces from points");
  const long n_fp = integerOf(splitFields(nfp.second)[0], path, nfp.first);
  for (long i = 0; i < n_fp; ++i) {
    const FaceRecord fr = faceRecord("faces from points", "points");
    Polygon3 poly;
    for (long j = 0; j < fr.n; ++j) poly.vertices.push_back(index(fr.fields[static_cast<std::size_t>(j + 1)], fr.line, n_points, base));
    addFace(poly, fr);
  }
  for (std::size_t i = 0; i < lines.size(); ++i)
    if (!line_used[i]) m.lines.push_back(lines[i]);
  // Cylinders and circles: counted, not triangulated.
  for (const char* what : {"cylinders", "circles"}) {
    if (k >= rec.size()) break;
    const auto& nc = next(what);
    const long n = integerOf(splitFields(nc.second)[0], path, nc.first);
    for (long i = 0; i < n; ++i) next(what);
    if (n > 0) m.warnings.push_back(path + ": " + std::to_string(n) + " " + what + " left out of the surface");
  }
  if (k < rec.size()) throw fileError(path, rec[k].first, "unexpected content after the circles: '" + rec[k].second + "'");
}

}  // namespace

PolygonModel readCao(const std::string& path) {
  PolygonModel m;
  int files = 0;
  readCaoInto(path, m, 0, files);
  return m;
}

PolygonModel readWrl(const std::string& path) {
  requireReadableFile(path, "VRML file");
  std::ifstream in(path);
  if (!in) throw fileError(path, 0, "cannot open VRML file");
  // Tokens with their line numbers; brackets, braces and commas split tokens.
  std::vector<std::pair<long, std::string>> tok;
  std::string line;
  long no = 0;
  while (std::getline(in, line)) {
    ++no;
    const auto h = line.find('#');
    if (h != std::string::npos) line.resize(h);
    std::string cur;
    for (char c : line) {
      if (c == '[' || c == ']' || c == '{' || c == '}') {
        if (!cur.empty()) tok.emplace_back(no, cur);
        cur.clear();
        tok.emplace_back(no, std::string(1, c));
      } else if (c == ' ' || c == '\t' || c == ',' || c == '\r') {
        if (!cur.empty()) tok.emplace_back(no, cur);
        cur.clear();
      } else {
        cur += c;
      }
    }
    if (!cur.empty()) tok.emplace_back(no, cur);
  }
  PolygonModel m;
  int base = 0;
  bool faces = false;  // inside an IndexedFaceSet (an IndexedLineSet's indices are lines, not faces)
  std::size_t line_sets = 0;
  for (std::size_t k = 0; k < tok.size(); ++k) {
    if (tok[k].second == "IndexedFaceSet") faces = true;
    if (tok[k].second == "IndexedLineSet") {
      faces = false;
      ++line_sets;
    }
    if (!faces && tok[k].second == "coordIndex") continue;
    if (tok[k].second == "point" && k + 1 < tok.size() && tok[k + 1].second == "[") {
      base = static_cast<int>(m.vertices.size());
      std::vector<double> v;
      for (k += 2; k < tok.size() && tok[k].second != "]"; ++k) v.push_back(numberOf(tok[k].second, path, tok[k].first));
      if (v.size() % 3 != 0) throw fileError(path, tok[k < tok.size() ? k : k - 1].first, "point list is not a list of X Y Z triples");
      for (std::size_t i = 0; i < v.size(); i += 3) m.vertices.emplace_back(v[i], v[i + 1], v[i + 2]);
    } else if (tok[k].second == "coordIndex" && k + 1 < tok.size() && tok[k + 1].second == "[") {
      const long count = static_cast<long>(m.vertices.size()) - base;
      Polygon3 poly;
      const long start_line = tok[k].first;
      for (k += 2; k < tok.size() && tok[k].second != "]"; ++k) {
        const long v = integerOf(tok[k].second, path, tok[k].first);
        if (v == -1) {
          if (poly.vertices.size() < 3) throw fileError(path, tok[k].first, "a face has fewer than three points");
          m.faces.push_back(poly);
          poly.vertices.clear();
          continue;
        }
        if (v < 0 || v >= count) throw fileError(path, tok[k].first, "coordIndex " + tok[k].second + " is out of range");
        poly.vertices.push_back(static_cast<int>(v) + base);
      }
      if (!poly.vertices.empty()) {
        if (poly.vertices.size() < 3) throw fileError(path, start_line, "a face has fewer than three points");
        m.faces.push_back(poly);
      }
    }
  }
  if (line_sets) m.warnings.push_back(path + ": " + std::to_string(line_sets) + " IndexedLineSet(s) left out of the surface");
  if (m.faces.empty()) throw fileError(path, 0, "no IndexedFaceSet faces found");
  return m;
}

PolygonModel readObj(const std::string& path) {
  PolygonModel m;
  for (const auto& [no, l] : records(path)) {
    const auto f = splitFields(l);
    if (f[0] == "v") {
      if (f.size() < 4) throw fileError(path, no, "a vertex has three coordinates");
      m.vertices.emplace_back(numberOf(f[1], path, no), numberOf(f[2], path, no), numberOf(f[3], path, no));
    } else if (f[0] == "f") {
      Polygon3 poly;
      for (std::size_t i = 1; i < f.size(); ++i) {
        long v = integerOf(f[i].substr(0, f[i].find('/')), path, no);
        v = v < 0 ? static_cast<long>(m.vertices.size()) + v : v - 1;
        if (v < 0 || v >= static_cast<long>(m.vertices.size())) throw fileError(path, no, "face index " + f[i] + " is out of range");
        poly.vertices.push_back(static_cast<int>(v));
      }
      if (poly.vertices.size() < 3) throw fileError(path, no, "a face has fewer than three vertices");
      m.faces.push_back(poly);
    }
  }
  return m;
}

TriangleMesh triangulate(const PolygonModel& m, const std::string& source, double tol) {
  TriangleMesh out;
  out.vertices = m.vertices;
  for (std::size_t fi = 0; fi < m.faces.size(); ++fi) {
    const auto& v = m.faces[fi].vertices;
    if (v.size() < 3) throw fileError(source, 0, "face " + std::to_string(fi) + " has fewer than three points");
    if (v.size() == 3) {
      out.triangles.push_back({v[0], v[1], v[2]});
      continue;
    }
    // Best-fit plane; polygons that are not planar within tol of their size are refused.
    Vec3 c = Vec3::Zero();
    for (int i : v) c += m.vertices[static_cast<std::size_t>(i)];
    c /= static_cast<double>(v.size());
    Eigen::MatrixXd A(static_cast<Eigen::Index>(v.size()), 3);
    double size = 0;
    for (std::size_t i = 0; i < v.size(); ++i) {
      A.row(static_cast<Eigen::Index>(i)) = (m.vertices[static_cast<std::size_t>(v[i])] - c).transpose();
      size = std::max(size, A.row(static_cast<Eigen::Index>(i)).norm());
    }
    Eigen::JacobiSVD<Eigen::MatrixXd> svd(A, Eigen::ComputeThinV);
    const Vec3 n = svd.matrixV().col(2);
    double dev = 0;
    for (Eigen::Index i = 0; i < A.rows(); ++i) dev = std::max(dev, std::abs(A.row(i).dot(n)));
    if (dev > tol * size * 2)
      throw fileError(source, 0,
                      "face " + std::to_string(fi) + (m.faces[fi].name.empty() ? "" : " (" + m.faces[fi].name + ")") +
                          " is not planar: a vertex lies " + std::to_string(dev) + " from its plane");
    // Ear clipping in the plane, oriented like the polygon (Newell normal).
    Vec3 newell = Vec3::Zero();
    for (std::size_t i = 0; i < v.size(); ++i)
      newell += m.vertices[static_cast<std::size_t>(v[i])].cross(m.vertices[static_cast<std::size_t>(v[(i + 1) % v.size()])]);
    const Vec3 nz = newell.norm() > 0 ? newell.normalized() : n;
    const Vec3 ux = (std::abs(nz.x()) < 0.9 ? Vec3::UnitX() : Vec3::UnitY()).cross(nz).normalized();
    const Vec3 uy = nz.cross(ux);
    std::vector<Eigen::Vector2d> p;
    for (int i : v) p.emplace_back((m.vertices[static_cast<std::size_t>(i)] - c).dot(ux), (m.vertices[static_cast<std::size_t>(i)] - c).dot(uy));
    std::vector<int> idx(v.size());
    for (std::size_t i = 0; i < v.size(); ++i) idx[i] = static_cast<int>(i);
    auto cross2 = [](const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& q) {
      return (b - a).x() * (q - a).y() - (b - a).y() * (q - a).x();
    };
    if (v.size() > kMaxEarClipVertices) {
      // Bounded work on any input: ear clipping is quadratic or worse in a face's size, so a face
      // this large must be convex (checked in one pass: every turn the same way, one turn in all)
      // and is fanned from its first vertex.
      double turning = 0;
      bool convex = true;
      for (std::size_t i = 0; i < p.size() && convex; ++i) {
        const Eigen::Vector2d &a = p[i], &b = p[(i + 1) % p.size()], &d = p[(i + 2) % p.size()];
        const Eigen::Vector2d e1 = b - a, e2 = d - b;
        const double cr = e1.x() * e2.y() - e1.y() * e2.x();
        // A vertex may lie inwards of its neighbours' line by a file's rounding (1e-6 of the face's
        // size: a finely sampled circle written with six decimals is convex; fanning it overlaps
        // by no more than that).
        convex = cr >= -1e-6 * size * (e1.norm() + e2.norm());
        turning += std::atan2(cr, e1.dot(e2));
      }
      if (!convex || std::abs(turning - 2 * M_PI) > 1e-6)
        throw fileError(source, 0,
                        "face " + std::to_string(fi) + (m.faces[fi].name.empty() ? "" : " (" + m.faces[fi].name + ")") + " has " +
                            std::to_string(v.size()) + " vertices and is not convex: a face of more than " + std::to_string(kMaxEarClipVertices) +
                            " vertices must be convex (split it into smaller faces)");
      for (std::size_t i = 1; i + 1 < v.size(); ++i) out.triangles.push_back({v[0], v[i], v[i + 1]});
      continue;
    }
    while (idx.size() > 3) {
      bool clipped = false;
      for (std::size_t i = 0; i < idx.size(); ++i) {
        const int a = idx[(i + idx.size() - 1) % idx.size()], b = idx[i], d = idx[(i + 1) % idx.size()];
        if (cross2(p[static_cast<std::size_t>(a)], p[static_cast<std::size_t>(b)], p[static_cast<std::size_t>(d)]) <= 1e-15) continue;  // reflex
        bool inside = false;
        for (int q : idx) {
          if (q == a || q == b || q == d) continue;
          const auto& Q = p[static_cast<std::size_t>(q)];
          if (cross2(p[static_cast<std::size_t>(a)], p[static_cast<std::size_t>(b)], Q) >= 0 &&
              cross2(p[static_cast<std::size_t>(b)], p[static_cast<std::size_t>(d)], Q) >= 0 &&
              cross2(p[static_cast<std::size_t>(d)], p[static_cast<std::size_t>(a)], Q) >= 0) {
            inside = true;
            break;
          }
        }
        if (inside) continue;
        out.triangles.push_back({v[static_cast<std::size_t>(a)], v[static_cast<std::size_t>(b)], v[static_cast<std::size_t>(d)]});
        idx.erase(idx.begin() + static_cast<long>(i));
        clipped = true;
        break;
      }
      if (!clipped) break;
    }
    if (idx.size() == 3)
      out.triangles.push_back({v[static_cast<std::size_t>(idx[0])], v[static_cast<std::size_t>(idx[1])], v[static_cast<std::size_t>(idx[2])]});
    else
      for (std::size_t i = 1; i + 1 < idx.size(); ++i)  // self-intersecting outline: fan what is left
        out.triangles.push_back({v[static_cast<std::size_t>(idx[0])], v[static_cast<std::size_t>(idx[i])], v[static_cast<std::size_t>(idx[i + 1])]});
  }
  return out;
}

TriangleMesh readMesh(const std::string& path, const Pose& T) {
  std::string ext = fs::path(path).extension().string();
  for (char& ch : ext) ch = static_cast<char>(std::tolower(ch));
  TriangleMesh m;
  if (ext == ".ply")
    m = readPlyMesh(path);
  else if (ext == ".obj")
    m = triangulate(readObj(path), path);
  else if (ext == ".cao")
    m = triangulate(readCao(path), path);
  else if (ext == ".wrl" || ext == ".vrml")
    m = triangulate(readWrl(path), path);
  else
    throw fileError(path, 0, "unknown mesh format '" + ext + "' (ply, obj, cao, wrl)");
  if (m.triangles.empty()) throw fileError(path, 0, "the mesh has no faces");
  if (!T.isIdentity())
    for (Vec3& v : m.vertices) v = T.block<3, 3>(0, 0) * v + T.block<3, 1>(0, 3);
  return m;
}

}  // namespace bench
