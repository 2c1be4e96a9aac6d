#include "src/history/noise_gate.h"

#include <filesystem>
#include <map>
#include <set>

#include "src/results/metric_defs.h"
#include "src/util/error.h"

namespace bench {

NoiseTable noiseFromDatabase(const ResultsDb& db, const std::string& new_folder, const nlohmann::json& new_summary, const HistoryOptions& o) {
  const std::string folder = std::filesystem::absolute(new_folder).lexically_normal().string();
  // The new folder's latest session: the runs the gate judges.
  long long session = 0;
  std::string started;
  {
    Statement q(db.sql(), "SELECT id, started_utc FROM sessions WHERE results_folder = ? ORDER BY started_utc DESC, id DESC LIMIT 1");
    q.bind(1, folder);
    if (!q.step()) throw Error(new_folder + ": not in the results database " + db.sql().path() + " (bench db import " + new_folder + " records it)");
    session = q.integer(0);
    started = q.text(1);
  }
  NoiseTable table;
  for (const nlohmann::json& row : new_summary.at("rows")) {
    const std::string d = row.at("dataset"), p = row.at("pipeline");
    const std::vector<StoredRun> runs = db.runs(d, p);
    std::string identity;
    for (const StoredRun& r : runs)
      if (r.session == session) identity = r.cell_identity;
    if (identity.empty()) continue;  // the folder's runs of this cell were not recorded
    // Sessions before the new one with the cell's identity, oldest first: per figure the mean of
    // each session's successful repeats; per session whether a repeat failed.
    std::map<long long, std::map<std::string, std::vector<double>>> values;
    std::map<long long, std::pair<int, int>> failed;  // failed, all
    std::vector<long long> order;
    for (const StoredRun& r : runs) {
      if (r.session == session || r.cell_identity != identity || r.started_utc > started) continue;
      if (order.empty() || order.back() != r.session) order.push_back(r.session);
      auto& f = failed[r.session];
      ++f.second;
      if (!r.ok()) {
        ++f.first;
        continue;
      }
      for (const auto& [key, v] : r.figures) values[r.session][key].push_back(v);
    }
    if (order.size() > static_cast<std::size_t>(o.window)) order.erase(order.begin(), order.end() - o.window);
    for (const MetricDef& m : summaryMetrics()) {
      if (m.gate == Gate::None || m.gate == Gate::Completeness) continue;
      std::vector<double> series;
      for (long long s : order) {
        const auto it = values[s].find(m.key);
        if (it == values[s].end() || it->second.empty()) continue;
        double sum = 0;
        for (double v : it->second) sum += v;
        series.push_back(sum / static_cast<double>(it->second.size()));
      }
      CellNoise n;
      n.model = fitNoise(series);
      // The new session's own repeats, from its summary.
      std::vector<double> latest;
      if (row.contains("metrics") && row["metrics"].contains(m.key) && row["metrics"][m.key].contains("values"))
        for (const auto& v : row["metrics"][m.key]["values"])
          if (v.is_number()) latest.push_back(v.get<double>());
      const int diverged = row.contains("diverged") && row["diverged"].is_array() ? static_cast<int>(row["diverged"].size()) : 0;
      const double reference = latest.empty() ? n.model.centre : latest.front();
      n.unstable = instability(n.model, latest, m.gate == Gate::Accuracy ? diverged : 0, row.value("ok", 0), floorFor(m, reference, o));
      if (n.model.points > 0 || !n.unstable.empty()) table[d + "/" + p + "/" + m.key] = n;
    }
    // Failing in some of the sessions and not in others: a failure now is the cell's, not news.
    int with_failure = 0;
    for (long long s : order) with_failure += failed[s].first > 0;
    if (with_failure > 0 && with_failure < static_cast<int>(order.size())) {
      CellNoise n;
      n.model.points = static_cast<int>(order.size());
      n.unstable = "a repeat failed in " + std::to_string(with_failure) + " of its last " + std::to_string(order.size()) + " sessions";
      table[d + "/" + p + "/status"] = n;
    }
  }
  return table;
}

}  // namespace bench
