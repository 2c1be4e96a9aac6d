#include "src/history/history_model.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>

#include "src/history/identity_diff.h"
#include "src/util/error.h"
#include "src/util/text.h"

namespace bench {

double floorFor(const MetricDef& m, double reference, const HistoryOptions& o) {
  if (m.gate == Gate::Time) return std::max(o.time_floor, o.time_tol * std::abs(reference));
  return std::max(o.abs_floor, o.tol * std::abs(reference));
}

namespace {
std::string figure(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.4g", v);
  return b;
}
}  // namespace

std::string instability(const NoiseModel& noise, const std::vector<double>& latest_repeats, int latest_diverged, int latest_ok, double floor) {
  if (noise.bimodal)
    return "bimodal over its last " + std::to_string(noise.points) + " sessions: " + figure(noise.low) + " in " + std::to_string(noise.low_n) + ", " +
           figure(noise.high) + " in " + std::to_string(noise.high_n) + ", alternating";
  if (repeatsDisagree(latest_repeats, floor)) {
    const auto [lo, hi] = std::minmax_element(latest_repeats.begin(), latest_repeats.end());
    return "its repeats disagree: " + figure(*lo) + " to " + figure(*hi) + " in one session";
  }
  if (latest_diverged > 0 && latest_diverged < latest_ok)
    return std::to_string(latest_diverged) + " of its " + std::to_string(latest_ok) + " repeats diverged, the others not";
  return "";
}

std::vector<CellHistory> cellHistories(const ResultsDb& db, const HistoryOptions& o) {
  const MetricDef* def = findMetric(o.metric);
  if (!def) {
    std::vector<std::string> keys;
    for (const MetricDef& m : summaryMetrics()) keys.push_back(m.key);
    throw Error("no figure '" + clip(o.metric) + "' (" + joinNames(keys) + ")");
  }
  const std::vector<StoredRun> runs = db.runs(o.dataset, o.pipeline);
  // Cells, then sessions in the order recorded (oldest first).
  std::map<std::pair<std::string, std::string>, std::vector<const StoredRun*>> cells;
  for (const StoredRun& r : runs) cells[{r.dataset, r.pipeline}].push_back(&r);
  std::vector<CellHistory> out;
  for (const auto& [key, list] : cells) {
    CellHistory h;
    h.dataset = key.first;
    h.pipeline = key.second;
    h.metric = *def;
    std::vector<const StoredRun*> firsts;  // a run of each point, for the identity changes
    for (const StoredRun* r : list) {
      if (h.points.empty() || h.points.back().session != r->session) {
        HistoryPoint p;
        p.session = r->session;
        p.started_utc = r->started_utc;
        p.revision = r->revision;
        p.name = r->name;
        p.results_folder = r->results_folder;
        p.machine = r->machine;
        h.points.push_back(p);
        firsts.push_back(r);
      }
      HistoryPoint& p = h.points.back();
      ++p.repeats;
      if (!r->ok()) {
        if (p.failure.empty()) p.failure = r->reason;
        continue;
      }
      ++p.ok;
      p.diverged += !r->diverged.empty();
      p.partial += !r->partial.empty();
      const auto f = r->figures.find(def->key);
      if (f != r->figures.end()) p.values.push_back(f->second);
    }
    std::vector<double> series;  // the session means so far
    std::size_t level = 0;       // where the current level began: a step starts a new one
    for (std::size_t i = 0; i < h.points.size(); ++i) {
      HistoryPoint& p = h.points[i];
      if (i > 0) p.changes = identityChanges(*firsts[i - 1], *firsts[i]);
      if (p.values.empty()) continue;
      double sum = 0;
      for (double v : p.values) sum += v;
      p.mean = sum / static_cast<double>(p.values.size());
      p.min = *std::min_element(p.values.begin(), p.values.end());
      p.max = *std::max_element(p.values.begin(), p.values.end());
      if (!series.empty()) {
        // The sessions before this one at the current level (at most the window): after a step
        // the next session is measured against the new level, never against the old one.
        const std::size_t from = std::max(level, series.size() - std::min<std::size_t>(static_cast<std::size_t>(o.window), series.size()));
        const std::vector<double> prior(series.begin() + static_cast<long>(from), series.end());
        const NoiseModel before = fitNoise(prior);
        const double delta = *p.mean - before.centre;
        if (prior.size() >= static_cast<std::size_t>(kMinNoiseHistory) && !before.bimodal && std::abs(delta) > floorFor(*def, before.centre, o) &&
            noiseZ(delta, before) > kNoiseZ) {
          p.step = true;
          p.change = before.centre != 0 ? delta / std::abs(before.centre) : 0;
          level = series.size();
        }
      }
      series.push_back(*p.mean);
    }
    const std::vector<double> recent(series.end() - std::min<long>(o.window, static_cast<long>(series.size())), series.end());
    h.noise = fitNoise(recent);
    if (h.noise.bimodal) {  // its moves inside the window are its two results alternating, not steps
      std::size_t with_mean = 0;
      for (HistoryPoint& p : h.points)
        if (p.mean && with_mean++ >= series.size() - recent.size()) p.step = false;
    }
    if (!h.points.empty()) {
      const HistoryPoint& last = h.points.back();
      h.unstable_why = instability(h.noise, last.values, last.diverged, last.ok, floorFor(*def, h.noise.centre, o));
      h.unstable = !h.unstable_why.empty();
    }
    out.push_back(std::move(h));
  }
  return out;
}

}  // namespace bench
