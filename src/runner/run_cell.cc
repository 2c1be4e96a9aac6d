#include "src/runner/run_cell.h"

#include <opencv2/core.hpp>

#include <cstdio>
#include <deque>
#include <optional>
#include <filesystem>

#include "datasets/loaders/registry.h"
#include "pipelines/registry.h"
#include "src/c2m/c2m.h"
#include "src/geo/georef.h"
#include "src/io/atomic_file.h"
#include "src/io/c2m_output.h"
#include "src/io/json_file.h"
#include "src/io/mesh_io.h"
#include "src/io/metrics_json.h"
#include "src/io/trajectory_io.h"
#include "src/runner/process.h"
#include "src/util/error.h"
#include "src/util/text.h"

namespace bench {
namespace fs = std::filesystem;

nlohmann::json CellSpec::toJson() const {
  return {{"dataset", dataset.toJson()}, {"pipeline", pipeline.toJson()}, {"repeat", repeat}, {"seed", seed},
          {"threads", threads}, {"timeout", timeout}, {"evaluation", evalOptionsToJson(eval)}};
}

CellSpec CellSpec::fromJson(const nlohmann::json& j) {
  CellSpec c;
  c.dataset = DatasetSpec::fromJson(j.at("dataset"));
  c.pipeline = PipelineSpec::fromJson(j.at("pipeline"));
  c.repeat = j.at("repeat");
  c.seed = j.at("seed");
  c.threads = j.at("threads");
  c.timeout = j.at("timeout");
  c.eval = evalOptionsFromJson(j.at("evaluation"));
  return c;
}

std::string CellSpec::label() const { return dataset.name + " / " + pipeline.name + " #" + std::to_string(repeat); }

int cellMain(const std::string& spec_path) {
  try {
    const CellSpec spec = CellSpec::fromJson(readJsonFile(spec_path));
    const fs::path dir = fs::path(spec_path).parent_path();
    cv::setNumThreads(spec.threads);  // OpenCV's own thread pool keeps to the run's share as well
    const Dataset data = loadDataset(spec.dataset);
    std::unique_ptr<Pipeline> p = createPipeline(spec.pipeline.type, Params(spec.pipeline.params, "pipeline.params"));
    RunContext ctx;
    ctx.work_dir = dir.string();
    ctx.seed = spec.seed;
    ctx.threads = spec.threads;
    ctx.progress = [](std::size_t done, std::size_t total) {
      std::fprintf(stderr, "@progress %zu %zu\n", done, total);
      std::fflush(stderr);
    };
    PipelineOutput out;
    const double t0 = monotonicSeconds();
    p->run(data, ctx, out);  // an external pipeline does not come back
    const double total = monotonicSeconds() - t0;
    if (out.trajectory.empty()) throw Error("the pipeline estimated no pose");
    writeTum((dir / "trajectory.txt").string(), out.trajectory);
    if (out.cloud && out.cloud->size() > 0) writePly((dir / "cloud.ply").string(), *out.cloud);
    nlohmann::json stages = nlohmann::json::object();
    for (const auto& [name, s] : out.stages) stages[name] = s;
    const nlohmann::json info = {{"stages_s", stages},
                                 {"pipeline_s", total},
                                 {"frames", data.frames.size()},
                                 {"estimated", out.trajectory.size()},
                                 {"fps", total > 0 ? static_cast<double>(data.frames.size()) / total : 0.0},
                                 {"notes", out.notes},
                                 {"extra", out.extra},
                                 {"tool_versions", p->toolVersions()}};
    writeFileAtomic((dir / "pipeline.json").string(), info.dump(2) + "\n");
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 2;
  }
}

nlohmann::json evaluateRun(const std::string& dir, const DatasetSpec& ds, const Dataset& data, const EvalOptions& eval,
                           Sim3* alignment) {
  const Trajectory gt = data.groundTruth();
  if (gt.empty()) return nullptr;
  const Trajectory est = readTum((fs::path(dir) / "trajectory.txt").string());
  EvalOptions o = eval;
  o.expected_frames = data.framesWithGroundTruth();
  const EvalResult r = evaluate(gt, est, o);
  if (alignment) *alignment = r.alignment;
  // The matched, aligned pair, for plots (scripts/figures.py) and for users' own analyses.
  writeTum((fs::path(dir) / "trajectory_aligned.txt").string(), r.est_aligned);
  writeTum((fs::path(dir) / "groundtruth_matched.txt").string(), r.gt_matched);
  if (ds.georef) {  // WGS84 and ECEF exports; the errors above stay in local metres
    const auto& g = *ds.georef;
    const GeoOrigin origin{g[0], g[1], g[2], g[3]};
    const std::vector<std::pair<std::string, Trajectory>> both = {{"estimate", r.est_aligned}, {"ground truth", r.gt_matched}};
    writeFileAtomic((fs::path(dir) / "trajectory_wgs84.geojson").string(), trajectoriesToGeoJson(origin, both));
    writeFileAtomic((fs::path(dir) / "trajectory.kml").string(), trajectoriesToKml(origin, both));
    writeFileAtomic((fs::path(dir) / "trajectory_ecef.txt").string(), trajectoryToEcef(origin, r.est_aligned));
  }
  return evalToJson(r, o);
}

nlohmann::json measureCloud(const std::string& dir, const Dataset& data, const Sim3& S, int threads) {
  const fs::path cloud_path = fs::path(dir) / "cloud.ply";
  if (!fs::exists(cloud_path) || data.reference_mesh.empty()) return nullptr;
  const TriangleMesh mesh = readMesh(data.reference_mesh, data.model_to_world);
  PointCloud cloud = readPlyCloud(cloud_path.string());
  // The trajectory's alignment (estimate -> ground truth) applies to the map as well.
  for (auto& p : cloud.points) p = S.apply(Vec3(p.cast<double>())).cast<float>();
  const AabbTree tree(mesh.vertices, mesh.triangles);
  C2MOptions o;
  o.threads = threads;
  const std::vector<float> d = cloudToMeshDistances(cloud.points, tree, o);
  const C2MStats st = c2mStatistics(d);
  writeC2MClouds((fs::path(dir) / "cloud_c2m.ply").string(), (fs::path(dir) / "cloud_c2m_colored.ply").string(), cloud.points, d, 1.0);
  nlohmann::json j = c2mToJson(st, true);
  j["mesh"] = data.reference_mesh;
  j["mesh_triangles"] = mesh.triangles.size();
  return j;
}

namespace {
nlohmann::json runIdentity(const CellSpec& spec) {
  return {{"dataset", spec.dataset.name}, {"dataset_type", spec.dataset.type}, {"pipeline", spec.pipeline.name},
          {"pipeline_type", spec.pipeline.type}, {"repeat", spec.repeat}, {"seed", spec.seed}};
}
}  // namespace

void writeFailedRun(const CellSpec& spec, const std::string& final_dir, const std::string& error, const std::string& log_tail,
                    const nlohmann::json& extra) {
  const fs::path partial = final_dir + ".partial";
  fs::remove_all(partial);
  fs::create_directories(partial);
  nlohmann::json m = runIdentity(spec);
  for (auto it = extra.begin(); it != extra.end(); ++it) m[it.key()] = it.value();
  m["status"] = "failed";
  m["error"] = error;
  m["stderr_tail"] = log_tail;
  writeFileAtomic((partial / "spec.json").string(), spec.toJson().dump(2) + "\n");
  writeFileAtomic((partial / "metrics.json").string(), m.dump(2) + "\n");
  fs::remove_all(final_dir);
  fs::rename(partial, final_dir);
}

CellOutcome runCell(const CellSpec& spec, const std::string& final_dir, const std::string& exe, const std::string& config_text,
                    const nlohmann::json& versions, const std::atomic<bool>* interrupt,
                    const std::function<void(std::size_t, std::size_t)>& progress) {
  const fs::path partial = final_dir + ".partial";
  fs::remove_all(partial);
  fs::create_directories(partial);
  writeFileAtomic((partial / "spec.json").string(), spec.toJson().dump(2) + "\n");
  writeFileAtomic((partial / "config.yaml").string(), config_text);

  std::deque<std::string> tail;
  std::string child_error;
  auto on_line = [&](const std::string& line) {
    std::size_t d, t;
    if (std::sscanf(line.c_str(), "@progress %zu %zu", &d, &t) == 2) {
      if (progress) progress(d, t);
      return;
    }
    if (startsWith(line, "error: ")) child_error = line.substr(7);
    tail.push_back(line);
    if (tail.size() > 25) tail.pop_front();
  };
  const ProcessResult pr = runIsolated({exe, "_cell", (partial / "spec.json").string()}, (partial / "log.txt").string(), spec.timeout,
                                       on_line, interrupt);
  CellOutcome out;
  if (pr.interrupted) {
    fs::remove_all(partial);
    out.error = "interrupted";
    return out;
  }
  nlohmann::json m = runIdentity(spec);
  nlohmann::json timing = {{"wall_s", pr.wall_s}, {"cpu_s", pr.cpu_s}, {"peak_rss_mb", pr.peak_rss_mb}};
  nlohmann::json vers = versions;
  const fs::path info_path = partial / "pipeline.json";
  if (fs::exists(info_path)) {
    try {
      const nlohmann::json info = readJsonFile(info_path.string());
      timing["stages_s"] = info.at("stages_s");
      timing["pipeline_s"] = info.at("pipeline_s");
      timing["fps"] = info.at("fps");
      m["frames"] = {{"total", info.at("frames")}, {"estimated", info.at("estimated")}};
      m["notes"] = info.at("notes");
      m["extra"] = info.at("extra");
      for (auto it = info.at("tool_versions").begin(); it != info.at("tool_versions").end(); ++it) vers[it.key()] = it.value();
    } catch (const std::exception& e) {
      child_error = std::string("pipeline.json unreadable: ") + e.what();
    }
  }
  m["timing"] = timing;
  std::string error;
  if (!pr.ok()) {
    error = pr.describe() + (child_error.empty() ? "" : ": " + child_error);
  } else {
    std::optional<Dataset> data;  // loaded once, for the trajectory and for the cloud
    Sim3 alignment;
    try {
      data = loadDataset(spec.dataset);
      m["eval"] = evaluateRun(partial.string(), spec.dataset, *data, spec.eval, &alignment);
    } catch (const std::exception& e) {
      error = std::string("evaluation: ") + e.what();
    }
    if (error.empty() && !m["eval"].is_null()) {
      try {
        const nlohmann::json c2m = measureCloud(partial.string(), *data, alignment, spec.threads);
        if (!c2m.is_null()) m["c2m"] = c2m;
      } catch (const std::exception& e) {
        m["c2m_error"] = e.what();  // the trajectory's figures stand; the cloud could not be measured
      }
    }
  }
  m["status"] = error.empty() ? "ok" : "failed";
  if (!error.empty()) {
    m["error"] = error;
    std::string t;
    for (const std::string& l : tail) t += l + "\n";
    m["stderr_tail"] = t;
  }
  writeFileAtomic((partial / "timing.json").string(), timing.dump(2) + "\n");
  writeFileAtomic((partial / "versions.json").string(), vers.dump(2) + "\n");
  writeFileAtomic((partial / "metrics.json").string(), m.dump(2) + "\n");
  fs::remove_all(final_dir);
  fs::rename(partial, final_dir);
  out.ok = error.empty();
  out.error = error;
  out.metrics = m;
  return out;
}

}  // namespace bench
