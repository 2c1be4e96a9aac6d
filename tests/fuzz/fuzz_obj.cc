// The OBJ reader and the polygon triangulation behind every polygon format (src/io/mesh_io.cc) on
// any bytes: bench::Error is fine; a crash, a sanitizer report, another exception, a triangle
// index outside the vertices, or a face that is neither triangulated nor refused is a finding.
// The corpus has faces of many vertices (a finely sampled circle, a concave comb), so that the
// bounded-work rule for large faces is explored.
#include <cstddef>
#include <cstdint>

#include "src/io/mesh_io.h"
#include "src/util/error.h"
#include "tests/fuzz/fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace bench;
  const std::string path = fuzzFile(data, size, "m.obj");
  try {
    const PolygonModel p = readObj(path);
    const TriangleMesh m = triangulate(p, path);
    std::size_t expected = 0;
    for (const Polygon3& f : p.faces) expected += f.vertices.size() - 2;
    if (m.triangles.size() != expected) __builtin_trap();  // every face of n vertices gives n - 2 triangles
    for (const auto& t : m.triangles)
      for (int i : t)
        if (i < 0 || static_cast<std::size_t>(i) >= m.vertices.size()) __builtin_trap();
  } catch (const Error&) {
  }
  return 0;
}
