#include "src/runner/run_cell.h"

#include <unistd.h>

#include <cctype>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <deque>
#include <optional>
#include <filesystem>

#include "datasets/loaders/registry.h"
#include "src/c2m/c2m.h"
#include "src/geo/georef.h"
#include "src/io/atomic_file.h"
#include "src/io/c2m_output.h"
#include "src/io/json_file.h"
#include "src/io/mesh_io.h"
#include "src/io/metrics_json.h"
#include "src/io/trajectory_io.h"
#include "src/runner/identity.h"
#include "src/runner/process.h"
#include "src/util/error.h"
#include "src/util/text.h"

namespace bench {
namespace fs = std::filesystem;

namespace {
// Frames (by their stamps) that have a ground-truth partner under the evaluation's association:
// what a fully tracked run registers (a sparse ground truth does not lower it). `fallback` for
// stamps out of order, which no association by time can take.
std::size_t framesWithPartner(const std::vector<double>& stamps, const Trajectory& gt, const EvalOptions& eval, std::size_t fallback) {
  Trajectory frames;
  for (double t : stamps) frames.push(t, Pose::Identity());
  if (frames.empty() || !checkTrajectory(frames).ok()) return fallback;
  return associate(gt, frames, eval.association, eval.max_diff).size();
}
}  // namespace

void keepEvalInputs(const std::string& dir, const Dataset& data) {
  const Trajectory gt = data.groundTruth();
  nlohmann::json in = {{"ground_truth", !gt.empty()}, {"frames", data.frames.size()}};
  if (!gt.empty()) {
    const std::string text = "# timestamp tx ty tz qx qy qz qw\n" + formatTum(gt);
    writeFileAtomic((fs::path(dir) / "groundtruth.txt").string(), text);
    in["ground_truth_poses"] = gt.size();
    in["ground_truth_hash"] = hashText(text);  // of the file's bytes
    std::vector<double> stamps;
    for (const Frame& f : data.frames) stamps.push_back(f.stamp);
    in["frame_stamps"] = stamps;                                    // a re-evaluation with other association options recounts from them
    in["frames_with_ground_truth"] = data.framesWithGroundTruth();  // when the stamps are out of order
  }
  writeJsonFile((fs::path(dir) / "eval_input.json").string(), in, 2);
}

nlohmann::json evaluateRun(const std::string& dir, const DatasetSpec& ds, const EvalOptions& eval, const std::string& out_dir, Sim3* alignment) {
  const fs::path in_path = fs::path(dir) / "eval_input.json";
  if (!fs::exists(in_path))
    throw Error(dir +
                ": the run keeps no evaluation inputs (eval_input.json; runs made before they were kept cannot be re-evaluated "
                "against the ground truth they were made with: rerun them)");
  const nlohmann::json in = readJsonFile(in_path.string());
  if (!in.value("ground_truth", false)) return nullptr;
  const std::string gt_path = (fs::path(dir) / "groundtruth.txt").string();
  if (!fs::exists(gt_path) || hashText(readFile(gt_path)) != in.value("ground_truth_hash", ""))
    throw Error(gt_path + ": missing or changed since the run was made (its hash differs from eval_input.json)");
  const Trajectory gt = readTum(gt_path);
  const Trajectory est = readTum((fs::path(dir) / "trajectory.txt").string());
  EvalOptions o = eval;
  o.expected_frames = framesWithPartner(in.value("frame_stamps", std::vector<double>{}), gt, o, in.value("frames_with_ground_truth", std::size_t{0}));
  const EvalResult r = evaluate(gt, est, o);
  if (alignment) *alignment = r.alignment;
  if (!out_dir.empty()) {
    // The matched, aligned pair, for plots (scripts/figures.py) and for users' own analyses.
    writeTum((fs::path(out_dir) / "trajectory_aligned.txt").string(), r.est_aligned);
    writeTum((fs::path(out_dir) / "groundtruth_matched.txt").string(), r.gt_matched);
    if (ds.georef) {  // WGS84 and ECEF exports; the errors above stay in local metres
      const auto& g = *ds.georef;
      const GeoOrigin origin{g[0], g[1], g[2], g[3]};
      const std::vector<std::pair<std::string, Trajectory>> both = {{"estimate", r.est_aligned}, {"ground truth", r.gt_matched}};
      writeFileAtomic((fs::path(out_dir) / "trajectory_wgs84.geojson").string(), trajectoriesToGeoJson(origin, both));
      writeFileAtomic((fs::path(out_dir) / "trajectory.kml").string(), trajectoriesToKml(origin, both));
      writeFileAtomic((fs::path(out_dir) / "trajectory_ecef.txt").string(), trajectoryToEcef(origin, r.est_aligned));
    }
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
  C2MOptions o;
  o.threads = threads;
  const C2MResult r = cloudToMesh(cloud.points, mesh.vertices, mesh.triangles, o);
  const PseudoNormals& normals = *r.reference.normals;
  const std::vector<float>& d = r.distances;
  const C2MStats st = c2mStatistics(d);
  if (st.measured == 0)
    throw Error("no point of the cloud's " + std::to_string(st.points) + " could be measured against " + data.reference_mesh +
                " (all non-finite or beyond the distance cap)");
  writeC2MClouds((fs::path(dir) / "cloud_c2m.ply").string(), (fs::path(dir) / "cloud_c2m_colored.ply").string(), cloud.points, d, 1.0);
  nlohmann::json j = c2mToJson(st, true);
  j["mesh"] = data.reference_mesh;
  j["mesh_triangles"] = mesh.triangles.size();
  j["sign"] = toString(o.sign);
  j["mesh_closed"] = normals.closed();
  // Plausibility (docs/metrics.md): a map whose median distance is a tenth of the whole scene.
  Eigen::Vector3d lo = mesh.vertices.front(), hi = lo;
  for (const auto& v : mesh.vertices) {
    lo = lo.cwiseMin(v);
    hi = hi.cwiseMax(v);
  }
  const double scene = (hi - lo).norm();
  j["scene_extent_m"] = scene;
  if (st.median_abs > kDivergedC2MShareOfScene * scene) {
    char b[200];
    std::snprintf(b, sizeof b, "the C2M median %.4g m is more than %.0f %% of the scene's extent (%.4g m)", st.median_abs,
                  100 * kDivergedC2MShareOfScene, scene);
    j["diverged"] = b;
  }
  return j;
}

namespace {
// What every metrics.json starts with: where the run sits in the matrix and its identity.
nlohmann::json runHeader(const CellSpec& spec) {
  nlohmann::json h = {{"dataset", spec.dataset.name},   {"dataset_type", spec.dataset.type},
                      {"pipeline", spec.pipeline.name}, {"pipeline_type", spec.pipeline.type},
                      {"repeat", spec.repeat},          {"seed", spec.seed},
                      {"identity", runIdentity(spec)}};
  if (!spec.dataset.source.empty()) h["dataset_source"] = spec.dataset.source;  // the catalogue entry the data came from
  if (!spec.pipeline.sweep_base.empty()) h["sweep"] = {{"base", spec.pipeline.sweep_base}, {"params", spec.pipeline.sweep}};
  // A perturbed copy (the config's perturb:): the dataset it was made from and its levels.
  if (!spec.dataset.perturb_base.empty()) h["perturbation"] = {{"base", spec.dataset.perturb_base}, {"levels", spec.dataset.perturb_levels}};
  return h;
}

std::string hostName() {
  char h[256] = {0};
  if (::gethostname(h, sizeof h - 1) != 0) return "host";
  std::string s = h;
  for (char& c : s)
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '-') c = '_';
  return s;
}

// A name of its own for this attempt's partial folder: FINAL.partial-HOST-PID-N.
std::string newPartialDir(const std::string& final_dir) {
  static std::atomic<int> counter{0};
  return final_dir + ".partial-" + hostName() + "-" + std::to_string(::getpid()) + "-" + std::to_string(counter++);
}

// Partial folders of earlier attempts whose process (on this host) is gone. Those of a live
// process, or of another host (a SLURM node), are left alone: their owner may still write.
void removeDeadPartials(const std::string& final_dir) {
  const fs::path parent = fs::path(final_dir).parent_path();
  const std::string prefix = fs::path(final_dir).filename().string() + ".partial";
  if (!fs::is_directory(parent)) return;
  const std::string host = hostName();
  std::vector<fs::path> dead;
  for (const auto& e : fs::directory_iterator(parent)) {
    const std::string n = e.path().filename().string();
    if (!startsWith(n, prefix)) continue;
    const std::string rest = n.substr(prefix.size());  // "" (old style) or "-HOST-PID-N"
    bool alive = false;
    if (startsWith(rest, "-" + host + "-")) {
      const long pid = std::atol(rest.c_str() + host.size() + 2);
      alive = pid > 0 && (pid == ::getpid() || ::kill(static_cast<pid_t>(pid), 0) == 0);
    } else if (!rest.empty()) {
      alive = true;  // another host's
    }
    if (!alive) dead.push_back(e.path());
  }
  for (const fs::path& p : dead) {
    std::error_code ec;
    fs::remove_all(p, ec);
  }
}

// Moves a finished partial folder into place (replacing an earlier run of the same identity).
void publish(const fs::path& partial, const std::string& final_dir) {
  fs::remove_all(final_dir);
  fs::rename(partial, final_dir);
}

std::string joinTail(const std::deque<std::string>& tail) {
  std::string t;
  for (const std::string& l : tail) t += l + "\n";
  return t;
}
}  // namespace

void writeFailedRun(const CellSpec& spec, const std::string& final_dir, const std::string& error, const std::string& log_tail,
                    const nlohmann::json& extra) {
  removeDeadPartials(final_dir);
  const fs::path partial = newPartialDir(final_dir);
  fs::create_directories(partial);
  nlohmann::json m = runHeader(spec);
  for (auto it = extra.begin(); it != extra.end(); ++it) m[it.key()] = it.value();
  m["status"] = "failed";
  m["error"] = error;
  m["stderr_tail"] = log_tail;
  m["finished_utc"] = utcTimestamp(std::time(nullptr));
  writeJsonFile((partial / "spec.json").string(), spec.toJson(), 2);
  writeJsonFile((partial / "metrics.json").string(), m, 2);
  publish(partial, final_dir);
}

CellOutcome runCell(const CellSpec& spec, const std::string& final_dir, const std::string& exe, const std::string& config_text,
                    const nlohmann::json& versions, const std::atomic<bool>* interrupt, const std::function<void(std::size_t, std::size_t)>& progress,
                    const Dataset* preloaded) {
  CellOutcome out;
  removeDeadPartials(final_dir);
  const fs::path partial = newPartialDir(final_dir);
  try {
    fs::create_directories(partial);
    writeJsonFile((partial / "spec.json").string(), spec.toJson(), 2);
    writeFileAtomic((partial / "config.yaml").string(), config_text);
  } catch (const std::exception& e) {
    std::error_code ec;
    fs::remove_all(partial, ec);
    out.error = std::string("cannot record the run: ") + e.what();
    out.fatal = true;
    return out;
  }

  std::deque<std::string> tail;
  std::string child_error;
  auto on_line = [&](const std::string& line) {
    std::size_t d, t;
    if (std::sscanf(line.c_str(), "@progress %zu %zu", &d, &t) == 2) {
      if (progress) progress(d, t);
      return;
    }
    if (startsWith(line, "error: ")) child_error = clip(line.substr(7), 2000);
    tail.push_back(clip(line, 1000));
    if (tail.size() > 25) tail.pop_front();
  };
  const ProcessResult pr =
      runIsolated({exe, "_cell", (partial / "spec.json").string()}, (partial / "log.txt").string(), spec.timeout, on_line, interrupt);
  if (pr.interrupted) {
    std::error_code ec;
    fs::remove_all(partial, ec);
    out.error = "interrupted";
    return out;
  }
  nlohmann::json m = runHeader(spec);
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
    std::optional<Dataset> own;  // read here only when the matrix runner has not: for the trajectory and for the cloud
    const Dataset* data = preloaded;
    Sim3 alignment;
    try {
      if (!data) data = &own.emplace(loadDataset(spec.dataset));
      keepEvalInputs(partial.string(), *data);
      m["eval"] = evaluateRun(partial.string(), spec.dataset, spec.eval, partial.string(), &alignment);
    } catch (const std::exception& e) {
      error = std::string("evaluation: ") + e.what();
    }
    if (error.empty() && !m["eval"].is_null()) {
      try {
        const nlohmann::json c2m = measureCloud(partial.string(), *data, alignment, spec.threads);
        if (!c2m.is_null()) m["c2m"] = c2m;
        // Diverged: the numbers stay, the run is marked (its status is still ok).
        const std::string why = m["eval"].value("/plausibility/reason"_json_pointer, std::string());
        if (!why.empty())
          m["diverged"] = why;
        else if (!c2m.is_null() && c2m.contains("diverged"))
          m["diverged"] = c2m["diverged"];
        // Partial: too little to align (docs/metrics.md, "Partial runs"): numbers kept, marked, never best.
        const std::string thin = m["eval"].value("/plausibility/partial_reason"_json_pointer, std::string());
        if (!thin.empty()) m["partial"] = thin;
      } catch (const std::exception& e) {
        // The trajectory's figures stay in metrics.json, but a cell whose cloud was asked to be
        // measured and could not be is not a success.
        error = std::string("C2M: ") + e.what();
      }
    }
  }
  m["status"] = error.empty() ? "ok" : "failed";
  m["finished_utc"] = utcTimestamp(std::time(nullptr));
  if (!error.empty()) {
    m["error"] = error;
    m["stderr_tail"] = joinTail(tail);
  }
  try {
    writeJsonFile((partial / "timing.json").string(), timing, 2);
    writeJsonFile((partial / "versions.json").string(), vers, 2);
    writeJsonFile((partial / "metrics.json").string(), m, 2);
    publish(partial, final_dir);
  } catch (const std::exception& e) {
    // Nothing half-written is published: the partial folder goes and the run counts as failed.
    // A disk that is full, over quota or read-only fails every run after it too: the matrix
    // stops starting runs; so it does when not even the failure can be written. Any other
    // reason stays this run's: the matrix goes on.
    std::error_code ec;
    fs::remove_all(partial, ec);
    out.error = std::string("cannot record the run: ") + clip(e.what(), 500);
    out.fatal = dynamic_cast<const DiskError*>(&e) != nullptr || dynamic_cast<const std::filesystem::filesystem_error*>(&e) != nullptr;
    try {  // with the partial folder gone there may be room for the failure itself
      writeFailedRun(spec, final_dir, out.error, joinTail(tail), {{"timing", timing}});
    } catch (const std::exception&) {
      out.fatal = true;
    }
    return out;
  }
  out.ok = error.empty();
  out.error = error;
  out.metrics = m;
  return out;
}

}  // namespace bench
