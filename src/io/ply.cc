#include "src/io/ply.h"

#include <algorithm>
#include <stdexcept>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <sstream>

#include "src/io/atomic_file.h"
#include "src/util/error.h"
#include "src/util/text.h"

namespace bench {
namespace {

template <typename T>
void put(std::ostream& o, T v) {
  o.write(reinterpret_cast<const char*>(&v), sizeof(T));
}

enum class PlyType { Int8, UInt8, Int16, UInt16, Int32, UInt32, Float32, Float64, Unknown };

PlyType plyType(const std::string& t) {
  if (t == "char" || t == "int8") return PlyType::Int8;
  if (t == "uchar" || t == "uint8") return PlyType::UInt8;
  if (t == "short" || t == "int16") return PlyType::Int16;
  if (t == "ushort" || t == "uint16") return PlyType::UInt16;
  if (t == "int" || t == "int32") return PlyType::Int32;
  if (t == "uint" || t == "uint32") return PlyType::UInt32;
  if (t == "float" || t == "float32") return PlyType::Float32;
  if (t == "double" || t == "float64") return PlyType::Float64;
  return PlyType::Unknown;
}

std::size_t sizeOf(PlyType t) {
  switch (t) {
    case PlyType::Int8:
    case PlyType::UInt8:
      return 1;
    case PlyType::Int16:
    case PlyType::UInt16:
      return 2;
    case PlyType::Int32:
    case PlyType::UInt32:
    case PlyType::Float32:
      return 4;
    case PlyType::Float64:
      return 8;
    default:
      return 0;
  }
}

// The value of type V at b (unaligned; the file is little-endian, as this machine).
template <class V>
double load(const unsigned char* b) {
  V v;
  std::memcpy(&v, b, sizeof v);
  return static_cast<double>(v);
}

inline double decodeAs(const unsigned char* b, PlyType t) {
  switch (t) {
    case PlyType::Float32:
      return load<float>(b);
    case PlyType::Float64:
      return load<double>(b);
    case PlyType::UInt8:
      return b[0];
    case PlyType::Int8:
      return load<std::int8_t>(b);
    case PlyType::Int16:
      return load<std::int16_t>(b);
    case PlyType::UInt16:
      return load<std::uint16_t>(b);
    case PlyType::Int32:
      return load<std::int32_t>(b);
    case PlyType::UInt32:
      return load<std::uint32_t>(b);
    default:
      return 0;
  }
}

struct Property {
  std::string name, type, list_count_type;
  bool list = false;
  PlyType code = PlyType::Unknown, count_code = PlyType::Unknown;
};
struct Element {
  std::string name;
  std::size_t count = 0;
  std::vector<Property> props;
};
struct Header {
  bool ascii = false;
  std::vector<Element> elements;
  std::uint64_t body_bytes = 0;  // what the file holds after end_header
};

bool integerType(PlyType t) { return t != PlyType::Float32 && t != PlyType::Float64 && t != PlyType::Unknown; }

std::size_t typeSize(const std::string& t) {
  if (t == "char" || t == "uchar" || t == "int8" || t == "uint8") return 1;
  if (t == "short" || t == "ushort" || t == "int16" || t == "uint16") return 2;
  if (t == "int" || t == "uint" || t == "float" || t == "int32" || t == "uint32" || t == "float32") return 4;
  if (t == "double" || t == "float64") return 8;
  return 0;
}

double readBinary(std::istream& in, PlyType t) {
  unsigned char b[8];
  in.read(reinterpret_cast<char*>(b), static_cast<std::streamsize>(sizeOf(t)));
  return decodeAs(b, t);
}

Header readHeader(std::istream& in, const std::string& path) {
  std::string line;
  if (!std::getline(in, line) || trim(line) != "ply") throw fileError(path, 1, "not a PLY file (no 'ply' magic)");
  Header h;
  long no = 1;
  bool format_seen = false;
  while (std::getline(in, line)) {
    ++no;
    const std::vector<std::string> f = splitFields(line);
    if (f.empty()) continue;
    if (f[0] == "end_header") {
      if (!format_seen) throw fileError(path, no, "PLY header has no format line");
      // The counts must fit the file before anything is allocated for them: every value takes at
      // least its size in binary, and at least one byte in ASCII.
      const std::streampos body = in.tellg();
      in.seekg(0, std::ios::end);
      const std::streampos end = in.tellg();
      in.seekg(body);
      h.body_bytes = body >= 0 && end >= body ? static_cast<std::uint64_t>(end - body) : 0;
      long double need = 0;
      for (const Element& e : h.elements) {
        std::uint64_t row = 0;
        for (const Property& p : e.props) row += h.ascii ? 1 : sizeOf(p.list ? p.count_code : p.code);
        need += static_cast<long double>(e.count) * static_cast<long double>(row);
        if (need > static_cast<long double>(h.body_bytes))
          throw fileError(path, 0,
                          "PLY header declares " + std::to_string(e.count) + " " + clip(e.name) + " elements, more than the file's " +
                              std::to_string(h.body_bytes) + " bytes of data can hold (truncated or corrupt file)");
      }
      return h;
    }
    if (f[0] == "format") {
      format_seen = true;
      if (f.size() < 2) throw fileError(path, no, "malformed format line");
      if (f[1] == "ascii")
        h.ascii = true;
      else if (f[1] != "binary_little_endian")
        throw fileError(path, no, "unsupported PLY format '" + clip(f[1]) + "'");
    } else if (f[0] == "element") {
      long long c = 0;
      if (f.size() < 3 || !parseLong(f[2], c) || c < 0) throw fileError(path, no, "malformed element line");
      for (const Element& e : h.elements)
        if (e.name == f[1]) throw fileError(path, no, "element '" + clip(f[1]) + "' is declared twice");
      h.elements.push_back({f[1], static_cast<std::size_t>(c), {}});
    } else if (f[0] == "property") {
      if (h.elements.empty()) throw fileError(path, no, "property before any element");
      Property p;
      if (f.size() >= 5 && f[1] == "list") {
        p.list = true;
        p.list_count_type = f[2];
        p.type = f[3];
        p.name = f[4];
      } else if (f.size() >= 3) {
        p.type = f[1];
        p.name = f[2];
      } else {
        throw fileError(path, no, "malformed property line");
      }
      if (typeSize(p.type) == 0 || (p.list && typeSize(p.list_count_type) == 0))
        throw fileError(path, no, "unknown PLY property type '" + clip(p.list && typeSize(p.type) ? p.list_count_type : p.type) + "'");
      p.code = plyType(p.type);
      if (p.list) p.count_code = plyType(p.list_count_type);
      if (p.list && !integerType(p.count_code))
        throw fileError(path, no, "the count of list property '" + clip(p.name) + "' must be an integer type, not " + p.list_count_type);
      h.elements.back().props.push_back(p);
    }
  }
  throw fileError(path, 0, "PLY header has no end_header (truncated file?)");
}

// A list's length as read: a whole number that the rest of the file can hold.
std::size_t listCount(double n, const Header& h, const std::string& path, const Element& e, std::size_t row) {
  if (!(n >= 0) || n != std::floor(n) || n > static_cast<double>(h.body_bytes))
    throw fileError(
        path, 0,
        "element '" + clip(e.name) + "' row " + std::to_string(row) + ": list length " + std::to_string(n) + " is not a count the file can hold");
  return static_cast<std::size_t>(n);
}

// Visits every element's rows: cb(element, row values for scalar props, list values).
template <typename F>
void readBody(std::istream& in, const Header& h, const std::string& path, F cb) {
  for (const Element& e : h.elements) {
    std::vector<double> vals(e.props.size());
    std::vector<std::vector<double>> lists(e.props.size());
    bool fixed = !h.ascii;
    std::size_t stride = 0;
    for (const Property& p : e.props) {
      fixed = fixed && !p.list;
      stride += sizeOf(p.code);
    }
    if (fixed && stride > 0) {
      // Binary rows of fixed size: read in blocks (large clouds stream through a bounded buffer).
      const std::size_t rows_per_block = std::max<std::size_t>(1, (1 << 22) / stride);
      std::vector<unsigned char> buf(rows_per_block * stride);
      for (std::size_t r = 0; r < e.count;) {
        const std::size_t n = std::min(rows_per_block, e.count - r);
        in.read(reinterpret_cast<char*>(buf.data()), static_cast<std::streamsize>(n * stride));
        if (!in) throw fileError(path, 0, "truncated PLY data in element '" + clip(e.name) + "' near row " + std::to_string(r));
        for (std::size_t k = 0; k < n; ++k) {
          const unsigned char* row = buf.data() + k * stride;
          std::size_t off = 0;
          for (std::size_t q = 0; q < e.props.size(); ++q) {
            vals[q] = decodeAs(row + off, e.props[q].code);
            off += sizeOf(e.props[q].code);
          }
          cb(e, vals, lists);
        }
        r += n;
      }
      continue;
    }
    for (std::size_t r = 0; r < e.count; ++r) {
      for (std::size_t k = 0; k < e.props.size(); ++k) {
        const Property& p = e.props[k];
        if (h.ascii) {
          if (p.list) {
            double n;
            if (!(in >> n)) throw fileError(path, 0, "truncated PLY data in element '" + clip(e.name) + "' row " + std::to_string(r));
            lists[k].resize(listCount(n, h, path, e, r));
            for (double& v : lists[k]) in >> v;
          } else {
            in >> vals[k];
          }
        } else {
          if (p.list) {
            const double n = readBinary(in, p.count_code);
            if (!in) throw fileError(path, 0, "truncated PLY data in element '" + clip(e.name) + "' row " + std::to_string(r));
            lists[k].resize(listCount(n, h, path, e, r));
            for (double& v : lists[k]) v = readBinary(in, p.code);
          } else {
            vals[k] = readBinary(in, p.code);
          }
        }
        if (!in) throw fileError(path, 0, "truncated PLY data in element '" + clip(e.name) + "' row " + std::to_string(r));
      }
      cb(e, vals, lists);
    }
  }
}

}  // namespace

void writePly(const std::string& path, const PointCloud& c) {
  PointCloudView v;
  v.points = &c.points;
  if (!c.colors.empty()) v.colors = &c.colors;
  for (const auto& s : c.scalars) v.scalars.emplace_back(s.first, &s.second);
  writePly(path, v);
}

void writePly(const std::string& path, const PointCloudView& c) {
  const std::size_t n = c.points->size();
  if ((c.colors && c.colors->size() != n) || std::any_of(c.scalars.begin(), c.scalars.end(), [&](const auto& s) { return s.second->size() != n; }))
    throw std::invalid_argument("writePly: every per-point field needs one value per point");
  writeFileAtomic(path, [&](std::ostream& o) {
    o << "ply\nformat binary_little_endian 1.0\ncomment written by slam-bench\nelement vertex " << n
      << "\nproperty float x\nproperty float y\nproperty float z\n";
    if (c.colors) o << "property uchar red\nproperty uchar green\nproperty uchar blue\n";
    for (const auto& s : c.scalars) o << "property float " << s.first << "\n";
    o << "end_header\n";
    // Rows are packed into a buffer and written in blocks.
    const std::size_t row = 12 + (c.colors ? 3 : 0) + 4 * c.scalars.size();
    std::vector<char> buf;
    buf.reserve(std::min<std::size_t>(n, 1 << 16) * row);
    for (std::size_t i = 0; i < n; ++i) {
      auto add = [&](const void* p, std::size_t k) { buf.insert(buf.end(), static_cast<const char*>(p), static_cast<const char*>(p) + k); };
      add((*c.points)[i].data(), 12);
      if (c.colors) add((*c.colors)[i].data(), 3);
      for (const auto& s : c.scalars) add(&(*s.second)[i], 4);
      if (buf.size() >= (1u << 16) * row || i + 1 == n) {
        o.write(buf.data(), static_cast<std::streamsize>(buf.size()));
        buf.clear();
      }
    }
  });
}

void writePly(const std::string& path, const TriangleMesh& m) {
  writeFileAtomic(path, [&](std::ostream& o) {
    o << "ply\nformat binary_little_endian 1.0\ncomment written by slam-bench\nelement vertex " << m.vertices.size()
      << "\nproperty float x\nproperty float y\nproperty float z\n";
    const bool col = m.vertex_colors.size() == m.vertices.size() && !m.vertices.empty();
    if (col) o << "property uchar red\nproperty uchar green\nproperty uchar blue\n";
    o << "element face " << m.triangles.size() << "\nproperty list uchar int vertex_indices\nend_header\n";
    for (std::size_t i = 0; i < m.vertices.size(); ++i) {
      for (int k = 0; k < 3; ++k) put(o, static_cast<float>(m.vertices[i][k]));
      if (col)
        for (int k = 0; k < 3; ++k) put(o, m.vertex_colors[i][static_cast<std::size_t>(k)]);
    }
    for (const auto& t : m.triangles) {
      put(o, static_cast<std::uint8_t>(3));
      for (int k = 0; k < 3; ++k) put(o, static_cast<std::int32_t>(t[static_cast<std::size_t>(k)]));
    }
  });
}

PointCloud readPlyCloud(const std::string& path) {
  requireReadableFile(path, "PLY file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw fileError(path, 0, "cannot open PLY file");
  const Header h = readHeader(in, path);
  PointCloud c;
  // Property roles, found once from the vertex element.
  int ix = -1, iy = -1, iz = -1, ir = -1, ig = -1, ib = -1;
  std::vector<std::size_t> extra;  // other scalar properties, kept as named fields
  for (const Element& e : h.elements) {
    if (e.name != "vertex") continue;
    for (std::size_t k = 0; k < e.props.size(); ++k) {
      const std::string& n = e.props[k].name;
      const int ki = static_cast<int>(k);
      if (n == "x")
        ix = ki;
      else if (n == "y")
        iy = ki;
      else if (n == "z")
        iz = ki;
      else if (n == "red")
        ir = ki;
      else if (n == "green")
        ig = ki;
      else if (n == "blue")
        ib = ki;
      else if (!e.props[k].list)
        extra.push_back(k);
    }
    if (ix < 0 || iy < 0 || iz < 0) throw fileError(path, 0, "PLY vertices have no x, y, z properties");
    for (int k : {ix, iy, iz, ir, ig, ib})
      if (k >= 0 && e.props[static_cast<std::size_t>(k)].list)
        throw fileError(path, 0, "vertex property '" + e.props[static_cast<std::size_t>(k)].name + "' is a list, not a number");
    c.points.reserve(e.count);
    for (std::size_t k : extra) {
      c.scalars.emplace_back(e.props[k].name, std::vector<float>{});
      c.scalars.back().second.reserve(e.count);
    }
  }
  const bool color = ir >= 0 && ig >= 0 && ib >= 0;
  readBody(in, h, path, [&](const Element& e, const std::vector<double>& v, const std::vector<std::vector<double>>&) {
    if (e.name != "vertex") return;
    c.points.emplace_back(static_cast<float>(v[static_cast<std::size_t>(ix)]), static_cast<float>(v[static_cast<std::size_t>(iy)]),
                          static_cast<float>(v[static_cast<std::size_t>(iz)]));
    if (color)
      c.colors.push_back({static_cast<std::uint8_t>(v[static_cast<std::size_t>(ir)]), static_cast<std::uint8_t>(v[static_cast<std::size_t>(ig)]),
                          static_cast<std::uint8_t>(v[static_cast<std::size_t>(ib)])});
    for (std::size_t q = 0; q < extra.size(); ++q) c.scalars[q].second.push_back(static_cast<float>(v[extra[q]]));
  });
  return c;
}

TriangleMesh readPlyMesh(const std::string& path) {
  requireReadableFile(path, "PLY file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw fileError(path, 0, "cannot open PLY file");
  const Header h = readHeader(in, path);
  TriangleMesh m;
  for (const Element& e : h.elements) {  // room for what the header declares (readHeader checked that the file holds it)
    if (e.name == "vertex") m.vertices.reserve(e.count);
    if (e.name == "face") m.triangles.reserve(e.count);
  }
  readBody(in, h, path, [&](const Element& e, const std::vector<double>& v, const std::vector<std::vector<double>>& lists) {
    if (e.name == "vertex") {
      Eigen::Vector3d p;
      int found = 0;
      for (std::size_t k = 0; k < e.props.size(); ++k) {
        const std::string& n = e.props[k].name;
        if (n == "x" || n == "y" || n == "z") {
          if (e.props[k].list) throw fileError(path, 0, "vertex property '" + n + "' is a list, not a number");
          p[n[0] - 'x'] = v[k];
          ++found;
        }
      }
      if (found != 3) throw fileError(path, 0, "PLY vertices have no x, y, z properties");
      if (!p.allFinite())
        throw fileError(path, 0, "mesh vertex " + std::to_string(m.vertices.size()) + " is not finite (a vertex is a point in space)");
      m.vertices.push_back(p);
    } else if (e.name == "face") {
      for (std::size_t k = 0; k < e.props.size(); ++k) {
        if (!e.props[k].list) continue;
        const auto& idx = lists[k];
        if (idx.size() < 3) throw fileError(path, 0, "a PLY face has fewer than 3 vertices");
        if (!integerType(e.props[k].code))
          throw fileError(path, 0, "face property '" + e.props[k].name + "' holds " + e.props[k].type + " values: vertex indices are integers");
        for (double x : idx)
          if (x != std::floor(x) || x < 0 || x > 2147483647.0)
            throw fileError(path, 0, "a face refers to vertex " + std::to_string(x) + ": not a vertex index");
        for (std::size_t j = 1; j + 1 < idx.size(); ++j)
          m.triangles.push_back({static_cast<int>(idx[0]), static_cast<int>(idx[j]), static_cast<int>(idx[j + 1])});
        break;
      }
    }
  });
  for (const auto& t : m.triangles)
    for (int i : t)
      if (i < 0 || static_cast<std::size_t>(i) >= m.vertices.size())
        throw fileError(path, 0, "a face refers to vertex " + std::to_string(i) + " of " + std::to_string(m.vertices.size()));
  return m;
}

}  // namespace bench
