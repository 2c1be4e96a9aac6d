// bench c2m --cloud C --mesh M: cloud-to-mesh distances on their own.
#include <chrono>
#include <cstdio>
#include <cstring>
#include <future>
#include <optional>
#include <sys/resource.h>

#include "src/c2m/c2m.h"
#include "src/cli/args.h"
#include "src/util/parallel.h"
#include "src/cli/commands.h"
#include "src/cli/help.h"
#include "src/io/c2m_output.h"
#include "src/io/output_path.h"
#include "src/io/mesh_io.h"

namespace bench {

int cmdC2M(int argc, char** argv) {
  if (printHelp(argc, argv, "c2m")) return 0;
  const Args a(argc, argv, 2, {"unsigned", "json"}, {"cloud", "mesh", "max-dist", "thresholds", "out", "colored", "threads", "sign"});
  for (const char* k : {"out", "colored"})
    if (a.has(k)) refuseOverwritingInputs(a.text(k, ""), {a.text("cloud", ""), a.text("mesh", "")}, std::string("bench c2m --") + k);
  if (!a.has("cloud") || !a.has("mesh")) throw Error("--cloud and --mesh are required (bench c2m --help)");
  const auto t0 = std::chrono::steady_clock::now();
  // Mesh and cloud are read concurrently.
  auto mesh_future = std::async(std::launch::async, [&] { return readMesh(a.text("mesh", "")); });
  const PointCloud cloud = readPlyCloud(a.text("cloud", ""));
  const TriangleMesh mesh = mesh_future.get();
  if (cloud.points.empty()) throw Error(a.text("cloud", "") + ": the cloud has no points");
  const auto t1 = std::chrono::steady_clock::now();
  C2MOptions o;
  o.signed_distance = !a.flag("unsigned");
  try {
    o.sign = parseC2MSign(a.text("sign", "pseudonormal"));
  } catch (const std::invalid_argument& e) {
    throw Error(std::string("--sign: ") + e.what());
  }
  if (a.has("sign") && !o.signed_distance) throw Error("--sign goes with signed distances, not with --unsigned");
  o.max_distance = a.number("max-dist", o.max_distance);
  o.threads = static_cast<int>(a.integer("threads", 0, 0, maxThreads()));
  // A progress line on stderr for clouds of more than one chunk, at most once a second.
  auto last = std::chrono::steady_clock::now();
  o.progress = [&](std::size_t done, std::size_t total) {
    const auto now = std::chrono::steady_clock::now();
    if (total <= o.chunk_points || (done < total && now - last < std::chrono::seconds(1))) return;
    last = now;
    std::fprintf(stderr, "c2m: %zu of %zu points (%.0f %%), %.1f s\n", done, total, 100.0 * static_cast<double>(done) / static_cast<double>(total),
                 std::chrono::duration<double>(now - t1).count());
  };
  const C2MResult r = cloudToMesh(cloud.points, mesh.vertices, mesh.triangles, o);
  const std::vector<float>& d = r.distances;
  const AabbTree& tree = r.reference.tree;
  const std::optional<PseudoNormals>& normals = r.reference.normals;
  const auto t2 = std::chrono::steady_clock::now();
  std::vector<double> th;
  for (const std::string& s : splitFields(a.text("thresholds", "0.1,0.2,0.5,1.0"), true)) {
    double v;
    if (!parseDouble(s, v) || !(v > 0)) throw Error("--thresholds takes positive numbers separated by commas");
    th.push_back(v);
  }
  const C2MStats st = c2mStatistics(d, th);
  if (a.has("out") || a.has("colored"))
    writeC2MClouds(a.text("out", a.text("colored", "") + ".distances.ply"), a.text("colored", ""), cloud.points, d, th.empty() ? 1.0 : th.back());
  struct rusage ru {};
  getrusage(RUSAGE_SELF, &ru);
  const double load_s = std::chrono::duration<double>(t1 - t0).count(), dist_s = std::chrono::duration<double>(t2 - t1).count();
  if (a.flag("json")) {
    nlohmann::json j = c2mToJson(st, o.signed_distance);
    j["mesh_triangles"] = mesh.triangles.size();
    j["degenerate_triangles"] = tree.degenerate();
    if (o.signed_distance) j["sign"] = toString(o.sign);
    if (normals)
      j["mesh_topology"] = {{"closed", normals->closed()},
                            {"edges", normals->edges()},
                            {"open_edges", normals->openEdges()},
                            {"vertices", normals->vertices()},
                            {"open_vertices", normals->openVertices()}};
    j["timing"] = {{"load_s", load_s}, {"distances_s", dist_s}, {"peak_rss_mb", ru.ru_maxrss / 1024.0}};
    std::printf("%s\n", j.dump(2).c_str());
  } else {
    std::printf("mesh %zu triangles (%zu degenerate left out)\n", mesh.triangles.size(), tree.degenerate());
    if (normals)
      std::printf("signed by pseudo-normals: %s (%zu of %zu edges and %zu of %zu vertices open: signed by their face there)\n",
                  normals->closed() ? "the mesh is closed" : "the mesh is not closed everywhere", normals->openEdges(), normals->edges(),
                  normals->openVertices(), normals->vertices());
    else if (o.signed_distance)
      std::printf("signed by the nearest triangle's normal (--sign face)\n");
    std::fputs(c2mToText(st).c_str(), stdout);
    std::printf("time: load %.3f s, distances %.3f s; peak memory %.0f MB\n", load_s, dist_s, ru.ru_maxrss / 1024.0);
  }
  return 0;
}

}  // namespace bench
