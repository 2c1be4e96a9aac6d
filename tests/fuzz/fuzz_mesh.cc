// Every mesh reader (PLY ASCII/binary, OBJ, CAO with its load() includes, WRL) and the PLY cloud
// reader on the same bytes: bench::Error is fine, anything else is a finding.
#include <cstddef>
#include <cstdint>

#include "src/io/mesh_io.h"
#include "src/io/ply.h"
#include "src/util/error.h"
#include "tests/fuzz/fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace bench;
  for (const char* name : {"m.ply", "m.obj", "m.cao", "m.wrl"}) {
    const std::string path = fuzzFile(data, size, name);
    try {
      const TriangleMesh m = readMesh(path);
      for (const auto& t : m.triangles)
        for (int i : t)
          if (i < 0 || static_cast<std::size_t>(i) >= m.vertices.size()) __builtin_trap();  // an index the reader let through
    } catch (const Error&) {
    }
  }
  try {
    (void)readPlyCloud(fuzzFile(data, size, "c.ply"));
  } catch (const Error&) {
  }
  return 0;
}
