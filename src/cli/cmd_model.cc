// bench model tin2poly IN.{ply,obj} OUT.{cao,wrl} [--angle DEG]
#include <cstdio>
#include <cstring>

#include "src/cli/args.h"
#include "src/cli/commands.h"
#include "src/cli/help.h"
#include "src/io/atomic_file.h"
#include "src/io/output_path.h"
#include "src/model/tin2poly.h"

namespace bench {

int cmdModel(int argc, char** argv) {
  if (argc < 3 || !std::strcmp(argv[2], "--help") || std::strcmp(argv[2], "tin2poly") != 0) {
    std::fputs(commandHelp("model").c_str(), stdout);
    return argc >= 3 && !std::strcmp(argv[2], "--help") ? 0 : 2;
  }
  const Args a(argc, argv, 3, {}, {"angle"});
  if (a.positional().size() != 2) throw Error("usage: bench model tin2poly IN OUT (bench model --help)");
  TinToPolyOptions o;
  o.angle_tol_deg = a.number("angle", o.angle_tol_deg);
  try {
    o.validate();
  } catch (const Error& e) {
    throw Error(std::string("--") + e.what());
  }
  refuseOverwritingInputs(a.positional()[1], {a.positional()[0]}, "bench model tin2poly");
  const TriangleMesh mesh = readMesh(a.positional()[0]);
  const TinToPolyResult r = tinToPolygons(mesh, o);
  const PolygonModel m = toPolygonModel(r);
  const std::string out = a.positional()[1];
  writeFileAtomic(out, endsWith(out, ".wrl") ? formatWrl(m) : formatCao(m));
  std::size_t holes = 0;
  for (const auto& f : r.faces) holes += f.holes.size();
  std::fprintf(stderr, "%zu triangles -> %zu polygon faces (%zu holes) in %s\n", mesh.triangles.size(), r.faces.size(), holes, out.c_str());
  return 0;
}

}  // namespace bench
