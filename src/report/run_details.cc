#include "src/report/run_details.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "src/io/json_file.h"
#include "src/io/trajectory_io.h"
#include "src/results/metric_defs.h"
#include "src/results/run_folder.h"
#include "src/util/subprocess.h"
#include "src/util/text.h"

namespace bench {
namespace fs = std::filesystem;
namespace {

// Four significant digits: enough for a plot, a fraction of the bytes.
double sig4(double x) {
  if (!std::isfinite(x) || x == 0) return 0;
  char b[32];
  std::snprintf(b, sizeof b, "%.4g", x);
  return std::strtod(b, nullptr);
}

std::vector<std::size_t> thinned(std::size_t n, std::size_t max_points) {
  std::vector<std::size_t> idx;
  if (n == 0) return idx;
  const std::size_t step = std::max<std::size_t>(1, (n + max_points - 1) / max_points);
  for (std::size_t i = 0; i < n; i += step) idx.push_back(i);
  if (idx.back() != n - 1) idx.push_back(n - 1);  // the last pose matters (last-pose error)
  return idx;
}

// The log's tail as text: control bytes other than newline and tab become '?'.
std::string logTail(const fs::path& log) {
  if (!fs::exists(log)) return "";
  std::string t = tailOfFile(log.string(), 25);
  if (t.size() > 6000) t = "..." + t.substr(t.size() - 6000);
  for (char& c : t)
    if (static_cast<unsigned char>(c) < 32 && c != '\n' && c != '\t') c = '?';
  return t;
}

// The aligned estimate against the matched ground truth: a top view on the two axes along which
// the ground truth spreads most, and the position error per matched pose over time.
void addTrajectories(const fs::path& dir, std::size_t max_points, nlohmann::json& out) {
  const fs::path est_file = dir / "trajectory_aligned.txt", gt_file = dir / "groundtruth_matched.txt";
  if (!fs::exists(est_file) || !fs::exists(gt_file)) return;
  Trajectory est, gt;
  try {
    est = readTum(est_file.string());
    gt = readTum(gt_file.string());
  } catch (const std::exception& e) {
    out["plot_error"] = clip(e.what());
    return;
  }
  if (est.size() != gt.size() || gt.empty()) {
    out["plot_error"] = "trajectory_aligned.txt and groundtruth_matched.txt differ in length";
    return;
  }
  const Eigen::Matrix3Xd g = gt.positions(), e = est.positions();
  const Eigen::Vector3d range = g.rowwise().maxCoeff() - g.rowwise().minCoeff();
  int a = 0, b = 1;
  std::vector<int> order = {0, 1, 2};
  std::sort(order.begin(), order.end(), [&](int i, int j) { return range[i] > range[j]; });
  a = std::min(order[0], order[1]);
  b = std::max(order[0], order[1]);
  const char* names = "xyz";
  nlohmann::json gpts = nlohmann::json::array(), epts = nlohmann::json::array(), t = nlohmann::json::array(), err = nlohmann::json::array();
  const double t0 = gt.hasStamps() ? gt.stamps.front() : 0;
  for (std::size_t i : thinned(gt.size(), max_points)) {
    gpts.push_back({sig4(g(a, static_cast<long>(i))), sig4(g(b, static_cast<long>(i)))});
    epts.push_back({sig4(e(a, static_cast<long>(i))), sig4(e(b, static_cast<long>(i)))});
    t.push_back(sig4(gt.hasStamps() ? gt.stamps[i] - t0 : static_cast<double>(i)));
    err.push_back(sig4((e.col(static_cast<long>(i)) - g.col(static_cast<long>(i))).norm()));
  }
  out["top"] = {{"axes", {std::string(1, names[a]), std::string(1, names[b])}}, {"gt", gpts}, {"est", epts}};
  out["pos_error"] = {{"t", t}, {"e", err}, {"time_unit", gt.hasStamps() ? "s" : "pose"}};
}

nlohmann::json detailOf(const std::string& run_dir, const std::string& rel, const std::string& dataset, const std::string& pipeline, int repeat,
                        std::size_t max_points) {
  nlohmann::json d = {{"dir", rel}, {"dataset", dataset}, {"pipeline", pipeline}, {"repeat", repeat}};
  const fs::path dir = fs::path(run_dir) / rel;
  if (!fs::is_directory(dir)) {
    d["status"] = "missing";
    d["error"] = "the run has not run";
    return d;
  }
  nlohmann::json files = nlohmann::json::array();
  for (const auto& f : fs::directory_iterator(dir))
    if (f.is_regular_file()) files.push_back(f.path().filename().string());
  std::sort(files.begin(), files.end());
  d["files"] = files;
  d["log"] = logTail(dir / "log.txt");
  nlohmann::json m;
  try {
    m = readJsonFile((dir / "metrics.json").string());
  } catch (const std::exception& e) {
    d["status"] = "failed";
    d["error"] = "no readable metrics.json: " + clip(e.what());
    return d;
  }
  d["status"] = m.value("status", "unknown");
  if (m.contains("error")) d["error"] = clip(m["error"].is_string() ? m["error"].get<std::string>() : m["error"].dump(), 2000);
  if (m.contains("diverged") && m["diverged"].is_string()) d["diverged"] = m["diverged"];
  if (m.contains("partial") && m["partial"].is_string()) d["partial"] = m["partial"];
  nlohmann::json figures = nlohmann::json::array();
  for (const MetricDef& def : summaryMetrics()) {
    const nlohmann::json::json_pointer p(def.pointer);
    if (m.contains(p) && m[p].is_number()) figures.push_back({def.key, def.heading(), fixed(m[p].get<double>(), def.precision)});
  }
  d["figures"] = figures;
  if (m.contains("/timing/stages_s"_json_pointer) && m["/timing/stages_s"_json_pointer].is_object()) {
    nlohmann::json stages = nlohmann::json::array();
    for (auto it = m["/timing/stages_s"_json_pointer].begin(); it != m["/timing/stages_s"_json_pointer].end(); ++it)
      if (it->is_number()) stages.push_back({it.key(), sig4(it->get<double>())});
    d["stages"] = stages;
  }
  if (m.contains("/c2m/histogram/counts"_json_pointer) && m.contains("/c2m/histogram/edges_m"_json_pointer)) {
    nlohmann::json edges = nlohmann::json::array();
    for (const auto& x : m["/c2m/histogram/edges_m"_json_pointer])
      if (x.is_number()) edges.push_back(sig4(x.get<double>()));
    d["c2m"] = {{"edges", edges}, {"counts", m["/c2m/histogram/counts"_json_pointer]}, {"signed", m.value("/c2m/signed"_json_pointer, false)}};
  }
  if (d["status"] == "ok") addTrajectories(dir, max_points, d);
  return d;
}

}  // namespace

nlohmann::json collectRunDetails(const std::string& run_dir, const nlohmann::json& manifest, std::size_t max_points) {
  nlohmann::json out = nlohmann::json::array();
  if (manifest.contains("runs") && manifest["runs"].is_array()) {
    for (const auto& r : manifest["runs"])
      out.push_back(detailOf(run_dir, r.value("dir", ""), r.value("dataset", ""), r.value("pipeline", ""), r.value("repeat", -1), max_points));
  } else {
    for (const RunFolder& f : listRunFolders(run_dir)) {
      long long k = -1;
      parseLong(f.name.substr(std::min<std::size_t>(4, f.name.size())), k);
      out.push_back(detailOf(run_dir, fs::relative(f.path, run_dir).string(), f.dataset, f.pipeline, static_cast<int>(k), max_points));
    }
  }
  return out;
}

}  // namespace bench
