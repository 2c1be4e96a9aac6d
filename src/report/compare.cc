#include "src/report/compare.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <sstream>

#include "src/io/json_file.h"
#include "src/results/metric_defs.h"
#include "src/report/summary.h"
#include "src/util/error.h"
#include "src/util/text.h"

namespace bench {
namespace {

bool ok(const nlohmann::json& r) { return r.value("ok", 0) > 0 && r.value("ok", 0) == r.value("runs", 0); }

std::string repeats(const nlohmann::json& r) { return std::to_string(r.value("ok", 0)) + " of " + std::to_string(r.value("runs", 0)); }

std::size_t marked(const nlohmann::json& r, const char* list) {
  const nlohmann::json l = r.value(list, nlohmann::json::array());
  return l.is_array() ? l.size() : 0;
}

}  // namespace

nlohmann::json loadSummary(const std::string& path) {
  std::string file = path;
  if (std::filesystem::is_directory(path)) file = (std::filesystem::path(path) / "summary.json").string();
  if (!std::filesystem::exists(file)) throw fileError(file, 0, "no summary (run bench run or bench summary first)");
  try {
    const nlohmann::json j = readJsonFile(file);
    if (!j.is_object() || !j.contains("rows") || !j["rows"].is_array()) throw fileError(file, 0, "not a summary (no rows)");
    // The shape the gate and the report read, checked once here: a hand-edited or foreign file
    // is an error naming the row, not a library's type error later.
    for (std::size_t i = 0; i < j["rows"].size(); ++i) {
      const nlohmann::json& r = j["rows"][i];
      const std::string where = file + ": rows[" + std::to_string(i) + "]";
      if (!r.is_object() || !r.value("dataset", nlohmann::json()).is_string() || !r.value("pipeline", nlohmann::json()).is_string())
        throw Error(where + ": needs text 'dataset' and 'pipeline'");
      for (const char* k : {"runs", "ok"})
        if (!r.contains(k) || !r[k].is_number_integer()) throw Error(where + ": '" + k + "' must be a whole number");
      if (!r.contains("failures") || !r["failures"].is_array()) throw Error(where + ": 'failures' must be a list");
      for (const auto& f : r["failures"])
        if (!f.is_object() || !f.value("error", nlohmann::json("")).is_string()) throw Error(where + ": a failure must have a text 'error'");
      if (!r.contains("metrics") || !r["metrics"].is_object()) throw Error(where + ": 'metrics' must be a mapping");
      for (auto it = r["metrics"].begin(); it != r["metrics"].end(); ++it)
        for (const char* k : {"mean", "std", "n"})
          if (!it->is_object() || !it->contains(k) || !(*it)[k].is_number())
            throw Error(where + ": metric '" + clip(it.key()) + "' needs numbers mean, std and n");
    }
    return j;
  } catch (const nlohmann::json::exception& e) {
    throw fileError(file, 0, "unreadable summary: " + jsonProblem(e));
  }
}

CompareResult compareSummaries(const nlohmann::json& base, const nlohmann::json& cur, const CompareOptions& o) {
  CompareResult res;
  for (const auto& b : base.at("rows")) {
    const std::string d = b.at("dataset"), p = b.at("pipeline");
    const nlohmann::json* c = summaryRow(cur, d, p);
    if (!c) {
      res.rows.push_back({d, p, "-", 0, 0, ok(b), ok(b) ? "missing from the new run" : "missing (failed before)"});
      if (ok(b)) ++res.regressions;
      continue;
    }
    const CellNoise* status_noise = nullptr;
    if (o.noise) {
      const auto it = o.noise->find(d + "/" + p + "/status");
      if (it != o.noise->end() && !it->second.unstable.empty()) status_noise = &it->second;
    }
    // Every repeat a recorded run put back (reuse: true, the same identity and tools): nothing it
    // depends on changed, so it cannot have regressed; its figures are a past night's.
    const std::size_t reused = marked(*c, "reused");
    if (reused > 0 && reused == static_cast<std::size_t>(c->value("runs", 0))) {
      res.rows.push_back({d, p, "-", 0, 0, false, "reused: every repeat is a recorded run of the same identity and tools (not gated)"});
      continue;
    }
    if (ok(b) && !ok(*c) && status_noise) {  // a cell that fails now and then: its failing now is not news
      res.rows.push_back({d, p, "-", 0, 0, false, "unstable: " + status_noise->unstable + "; fails now: " + repeats(*c) + " repeats succeed"});
      res.rows.back().unstable = true;
      ++res.unstable;
      continue;
    }
    if (ok(b) && !ok(*c)) {
      std::string err;
      for (const auto& f : c->at("failures")) err = f.value("error", "");
      res.rows.push_back({d, p, "-", 0, 0, true,
                          "now failing: " + repeats(*c) + " repeats succeed (baseline: " + repeats(b) + ")" + (err.empty() ? "" : ": " + err)});
      ++res.regressions;
      continue;
    }
    if (marked(*c, "partial") > marked(b, "partial")) {  // too little to align now: not a result the baseline's was
      std::string why;
      for (const auto& f : c->at("partial")) why = f.value("reason", "");
      res.rows.push_back({d, p, "-", 0, 0, true,
                          "now partial: " + std::to_string(marked(*c, "partial")) + " of " + std::to_string(c->value("runs", 0)) +
                              " repeats (baseline: " + std::to_string(marked(b, "partial")) + "): " + why});
      ++res.regressions;
    }
    // A figure neither side's bench knows (renamed, or from another version) is never skipped.
    for (const auto* side : {&b, c})
      for (auto it = side->at("metrics").begin(); it != side->at("metrics").end(); ++it)
        if (!findMetric(it.key())) {
          res.rows.push_back({d, p, "-", 0, 0, true,
                              "unknown metric '" + clip(it.key()) + "' in the " + (side == &b ? "baseline" : "new summary") +
                                  " (renamed, or a summary of another bench version): the gate cannot check it"});
          ++res.regressions;
        }
    if (!ok(b) && ok(*c)) res.rows.push_back({d, p, "-", 0, 0, false, "fixed: succeeds now"});
    if (!ok(*c)) continue;
    for (const MetricDef& g : summaryMetrics()) {
      if (g.gate == Gate::None) continue;
      const std::string& key = g.key;
      if (!b.at("metrics").contains(key)) continue;
      if (!c->at("metrics").contains(key)) {  // a gated figure that vanished is not a pass
        res.rows.push_back({d, p, key, b["metrics"][key]["mean"], 0, true, "no longer measured", false});
        ++res.regressions;
        continue;
      }
      const double vb = b["metrics"][key]["mean"], vc = (*c)["metrics"][key]["mean"];
      const double worse = g.higher_is_better ? vb - vc : vc - vb;
      if (g.gate == Gate::Completeness) {  // an absolute share: a lost view is a regression however good the rest
        const bool regressed = worse > o.tol_registered + 1e-12;
        std::string note;
        if (regressed) {
          const CellCompleteness fb = completenessOf(b), fc = completenessOf(*c);
          char t[160];
          std::snprintf(t, sizeof t, "registered share fell %.3f -> %.3f", vb, vc);
          note = t;
          if (fb.expected > 0 && fc.expected > 0) note += " (" + completenessText(fb) + " -> " + completenessText(fc) + " frames)";
        }
        res.rows.push_back({d, p, key, vb, vc, regressed, note});
        if (regressed) ++res.regressions;
        continue;
      }
      const bool time = g.gate == Gate::Time;
      const double tol = time ? o.tol_time : o.tol_accuracy;
      const double floor = time ? o.abs_time : o.abs_accuracy;
      bool regressed = worse > floor && worse > tol * std::abs(vb);
      std::string note;
      bool unstable = false;
      if (o.noise) {
        const auto it = o.noise->find(d + "/" + p + "/" + key);
        if (it != o.noise->end() && !it->second.unstable.empty()) {
          unstable = true;
          note = "unstable: " + it->second.unstable;
        } else if (it != o.noise->end() && it->second.model.points >= kMinNoiseHistory && regressed) {
          // Beyond the floor: a regression only when beyond the noise as well (docs/metrics.md).
          const double z = noiseZ(worse, it->second.model);
          char t[160];
          std::snprintf(t, sizeof t, "%s the noise of its last %d sessions (z = %.1f %s 3.5)", z > kNoiseZ ? "beyond" : "within",
                        it->second.model.points, std::isfinite(z) ? z : 1e9, z > kNoiseZ ? ">" : "<=");
          if (!std::isfinite(z))
            std::snprintf(t, sizeof t, "beyond the noise: the cell was the same in each of its last %d sessions", it->second.model.points);
          note = t;
          regressed = z > kNoiseZ;
        }
      }
      res.rows.push_back({d, p, key, vb, vc, regressed && !unstable, note});
      res.rows.back().unstable = unstable;
      if (unstable) ++res.unstable;
      if (regressed && !unstable) ++res.regressions;
    }
  }
  for (const auto& c : cur.at("rows"))
    if (!summaryRow(base, c.at("dataset"), c.at("pipeline")))
      res.rows.push_back({c.at("dataset"), c.at("pipeline"), "-", 0, 0, false, "new cell (not in the baseline)"});
  return res;
}

std::string compareMarkdown(const CompareResult& r, const CompareOptions& o) {
  std::ostringstream s;
  char b[512];
  std::snprintf(b, sizeof b, "# Regression gate\n\nTolerances: accuracy %.0f %%, time %.0f %%, registered share %.2f. %d regression(s)",
                o.tol_accuracy * 100, o.tol_time * 100, o.tol_registered, r.regressions);
  s << b;
  if (o.noise)
    s << ", " << r.unstable << " unstable figure(s). A change beyond a tolerance is a regression only when it is also beyond the cell's noise "
      << "over its last sessions in the results database (a modified z-score above 3.5; docs/metrics.md, \"The gate and noise\")";
  s << ".\n\n"
    << "| dataset | pipeline | metric | baseline | new | change | status |\n|---|---|---|---:|---:|---:|---|\n";
  for (const auto& row : r.rows) {
    if (row.metric == "-") {
      s << "| " << row.dataset << " | " << row.pipeline << " | | | | | "
        << (row.regressed  ? "**REGRESSION**: "
            : row.unstable ? "**UNSTABLE** (not gated): "
                           : "")
        << row.note << " |\n";
      continue;
    }
    if (!row.note.empty() && row.measured) {  // a figure with its new value and what it means
      const double change = row.baseline != 0 ? (row.current - row.baseline) / std::abs(row.baseline) * 100 : 0;
      const char* status = row.regressed ? "**REGRESSION**: " : row.unstable ? "**UNSTABLE** (not gated): " : "ok: ";
      std::snprintf(b, sizeof b, "| %s | %s | %s | %.6g | %.6g | %+.1f %% | %s%s |\n", row.dataset.c_str(), row.pipeline.c_str(), row.metric.c_str(),
                    row.baseline, row.current, change, status, row.note.c_str());
      s << b;
      continue;
    }
    if (!row.note.empty()) {  // a figure without a new value
      std::snprintf(b, sizeof b, "| %s | %s | %s | %.6g | n/a | | %s%s |\n", row.dataset.c_str(), row.pipeline.c_str(), row.metric.c_str(),
                    row.baseline, row.regressed ? "**REGRESSION**: " : "", row.note.c_str());
      s << b;
      continue;
    }
    const double change = row.baseline != 0 ? (row.current - row.baseline) / std::abs(row.baseline) * 100 : 0;
    std::snprintf(b, sizeof b, "| %s | %s | %s | %.6g | %.6g | %+.1f %% | %s |\n", row.dataset.c_str(), row.pipeline.c_str(), row.metric.c_str(),
                  row.baseline, row.current, change, row.regressed ? "**REGRESSION**" : "ok");
    s << b;
  }
  return s.str();
}

}  // namespace bench
