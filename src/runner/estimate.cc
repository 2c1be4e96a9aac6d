#include "src/runner/estimate.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <set>

#include "src/io/json_file.h"
#include "src/runner/identity.h"

namespace bench {
namespace fs = std::filesystem;

namespace {
// Wall times of earlier runs of this cell (any repeat) made with the same dataset and pipeline.
std::vector<double> earlierTimes(const PlannedRun& r) {
  std::vector<double> out;
  const fs::path cell = fs::path(r.dir).parent_path();
  std::error_code ec;
  if (!fs::is_directory(cell, ec)) return out;
  const nlohmann::json now = runIdentity(r.spec);
  static const nlohmann::json::json_pointer kWall("/timing/wall_s");
  for (const auto& e : fs::directory_iterator(cell, ec)) {
    const fs::path m = e.path() / "metrics.json";
    if (!e.is_directory() || e.path().filename().string().rfind("rep-", 0) != 0 || !fs::exists(m)) continue;
    try {
      const nlohmann::json j = readJsonFile(m.string());
      const nlohmann::json& id = j.at("identity");
      if (id.value("dataset", "") != now["dataset"] || id.value("pipeline", "") != now["pipeline"]) continue;
      if (j.contains(kWall) && j[kWall].is_number() && j[kWall].get<double>() >= 0) out.push_back(j[kWall].get<double>());
    } catch (const std::exception&) {
      // an unreadable folder tells nothing about time
    }
  }
  return out;
}

std::string duration(double s) {
  char b[64];
  if (s < 90)
    std::snprintf(b, sizeof b, "%.0f s", s);
  else if (s < 5400)
    std::snprintf(b, sizeof b, "%.0f min", s / 60);
  else
    std::snprintf(b, sizeof b, "%.1f h", s / 3600);
  return b;
}
}  // namespace

MatrixEstimate estimateMatrix(const std::vector<PlannedRun>& all, const std::vector<PlannedRun>& todo, int parallel) {
  MatrixEstimate e;
  std::set<std::string> ds, ps;
  std::set<std::pair<std::string, std::string>> cells;
  for (const PlannedRun& r : all) {
    ds.insert(r.spec.dataset.name);
    ps.insert(r.spec.pipeline.name);
    cells.insert({r.spec.dataset.name, r.spec.pipeline.name});
  }
  e.datasets = ds.size();
  e.pipelines = ps.size();
  e.cells = cells.size();
  e.runs = all.size();
  e.todo = todo.size();
  e.parallel = parallel > 0 ? parallel : std::max<int>(1, static_cast<int>(todo.size()));
  // Known: the cell's own earlier runs; else the pipeline's mean over the cells that are known.
  std::vector<double> times(todo.size(), -1);
  std::map<std::string, std::vector<double>> of_pipeline;
  for (std::size_t i = 0; i < todo.size(); ++i) {
    const std::vector<double> t = earlierTimes(todo[i]);
    if (t.empty()) continue;
    double sum = 0;
    for (double x : t) sum += x;
    times[i] = sum / static_cast<double>(t.size());
    of_pipeline[todo[i].spec.pipeline.name].push_back(times[i]);
    ++e.known;
  }
  for (std::size_t i = 0; i < todo.size(); ++i) {
    if (times[i] >= 0) continue;
    const auto it = of_pipeline.find(todo[i].spec.pipeline.name);
    if (it == of_pipeline.end()) continue;
    double sum = 0;
    for (double x : it->second) sum += x;
    times[i] = sum / static_cast<double>(it->second.size());
    ++e.guessed;
  }
  std::vector<double> known;
  for (double t : times)
    if (t >= 0) known.push_back(t), e.run_seconds += t;
  // Longest first onto the slot that frees first.
  std::sort(known.rbegin(), known.rend());
  std::vector<double> slots(static_cast<std::size_t>(e.parallel), 0.0);
  for (double t : known) *std::min_element(slots.begin(), slots.end()) += t;
  e.wall_seconds = slots.empty() ? 0 : *std::max_element(slots.begin(), slots.end());
  return e;
}

std::string estimateText(const MatrixEstimate& e, int repeats) {
  char b[512];
  std::snprintf(b, sizeof b, "# matrix: %zu dataset%s x %zu pipeline%s = %zu cell%s, %d repeat%s: %zu run%s, %zu to run\n", e.datasets,
                e.datasets == 1 ? "" : "s", e.pipelines, e.pipelines == 1 ? "" : "s", e.cells, e.cells == 1 ? "" : "s", repeats,
                repeats == 1 ? "" : "s", e.runs, e.runs == 1 ? "" : "s", e.todo);
  std::string s = b;
  if (e.todo == 0) return s;
  if (e.known == 0) return s + "# estimated time: unknown (no earlier runs of these cells in this results folder)\n";
  const std::size_t unknown = e.todo - e.known - e.guessed;
  std::snprintf(b, sizeof b, "# estimated time: %s%s with %d at once (%s of run time), from earlier runs of %zu of the %zu",
                unknown ? "at least " : "", duration(e.wall_seconds).c_str(), e.parallel, duration(e.run_seconds).c_str(), e.known, e.todo);
  s += b;
  if (e.guessed) s += "; " + std::to_string(e.guessed) + " at their pipeline's mean elsewhere";
  if (unknown) s += "; " + std::to_string(unknown) + " unknown (not counted)";
  return s + "\n";
}

}  // namespace bench
