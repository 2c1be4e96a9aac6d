#include "src/report/summary.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <set>
#include <sstream>

#include "src/io/atomic_file.h"
#include "src/io/json_file.h"
#include "src/report/report_html.h"
#include "src/report/report_model.h"
#include "src/report/report_writers.h"
#include "src/results/run_folder.h"
#include "src/util/error.h"
#include "src/util/text.h"

namespace bench {
namespace fs = std::filesystem;

namespace {

std::vector<std::string> orderFrom(const nlohmann::json& manifest, const char* key, std::vector<std::string> found) {
  std::vector<std::string> out;
  if (manifest.contains(key))
    for (const auto& n : manifest[key])
      if (std::find(found.begin(), found.end(), n.get<std::string>()) != found.end()) out.push_back(n);
  std::sort(found.begin(), found.end());
  for (const auto& n : found)
    if (std::find(out.begin(), out.end(), n) == out.end()) out.push_back(n);
  return out;
}

std::string fmt(double v, int precision) {
  char b[64];
  std::snprintf(b, sizeof b, "%.*f", precision, v);
  return b;
}

// "mean" or "mean ± std" for a metric of a row, or the failure mark.
std::string cellText(const nlohmann::json& row, const MetricDef& m) {
  if (row.value("ok", 0) == 0) return "FAILED";
  if (!row["metrics"].contains(m.key)) return "n/a";  // not measured: no figure, never a zero
  const auto& s = row["metrics"][m.key];
  std::string t = fmt(s["mean"], m.precision);
  if (s["n"].get<int>() > 1) t += " ± " + fmt(s["std"], m.precision);
  // The registered share with its frames: 13/16 (0.812).
  if (m.key == "registered" && completenessOf(row).expected > 0) t = completenessText(completenessOf(row)) + " (" + t + ")";
  // A diverged or partial run keeps its numbers, marked (docs/metrics.md): never a clean-looking figure.
  if (row.contains("partial") && !row["partial"].empty()) t += " (PARTIAL)";
  if (row.contains("diverged") && !row["diverged"].empty()) t += " (DIVERGED)";
  return t;
}

}  // namespace

namespace {
// A stand-in for a run that has no readable result: it counts as a failed run of its cell.
nlohmann::json failedStandIn(int repeat, const std::string& error, bool missing) {
  return {{"status", "failed"}, {"repeat", repeat}, {"error", error}, {"missing", missing}};
}

std::string lastLine(const std::string& text) {
  std::string t = trim(text);
  const std::size_t nl = t.find_last_of('\n');
  return nl == std::string::npos ? t : trim(t.substr(nl + 1));
}

int repeatOf(const std::string& folder) {
  long long k = -1;
  return startsWith(folder, "rep-") && parseLong(folder.substr(4), k) ? static_cast<int>(k) : -1;
}
}  // namespace

nlohmann::json collectSummary(const std::string& run_dir) {
  nlohmann::json manifest = nlohmann::json::object();
  std::vector<std::string> problems;
  const fs::path mf = fs::path(run_dir) / "manifest.json";
  if (fs::exists(mf)) {
    try {
      manifest = readJsonFile(mf.string());
    } catch (const std::exception& e) {
      problems.push_back(mf.string() + ": unreadable (" + clip(e.what()) + "); the tables list every run folder found");
    }
  }
  struct Cell {
    std::vector<nlohmann::json> runs;
  };
  std::map<std::pair<std::string, std::string>, Cell> cells;
  std::vector<std::string> datasets, pipelines;
  std::set<std::string> revisions, configs;
  auto note = [&](const std::string& ds, const std::string& pl) {
    if (std::find(datasets.begin(), datasets.end(), ds) == datasets.end()) datasets.push_back(ds);
    if (std::find(pipelines.begin(), pipelines.end(), pl) == pipelines.end()) pipelines.push_back(pl);
  };
  // One run folder: its metrics, or a failed stand-in saying why there are none.
  auto readRun = [&](const fs::path& dir, int repeat, const std::string& identity) -> nlohmann::json {
    const fs::path m = dir / "metrics.json";
    if (!fs::exists(dir)) return failedStandIn(repeat, "missing: the run has not run (the matrix was interrupted or is incomplete)", true);
    if (!fs::exists(m)) return failedStandIn(repeat, "no metrics.json: the run did not finish", false);
    nlohmann::json j;
    try {
      j = readJsonFile(m.string());
      if (!j.is_object()) throw Error("not a JSON object");
    } catch (const std::exception& e) {
      return failedStandIn(repeat, "metrics.json unreadable (" + clip(e.what()) + ")", false);
    }
    if (!identity.empty() && j.value("/identity/hash"_json_pointer, std::string()) != identity)
      return failedStandIn(repeat, "made with other settings than this matrix (its identity differs): not counted", false);
    // Which harness revision and which config produced this run: mixed folders are flagged.
    try {
      revisions.insert(readJsonFile((dir / "versions.json").string()).value("git_revision", "?"));
    } catch (const std::exception&) {
    }
    if (fs::exists(dir / "config.yaml")) configs.insert(readFile((dir / "config.yaml").string()));
    return j;
  };
  if (manifest.contains("runs") && manifest["runs"].is_array()) {
    // The planned runs, exactly: a missing or unreadable one counts as a failed run of its cell,
    // and a folder the plan does not have is not in the tables.
    for (const auto& r : manifest["runs"]) {
      const std::string ds = r.value("dataset", ""), pl = r.value("pipeline", "");
      note(ds, pl);
      cells[{ds, pl}].runs.push_back(readRun(fs::path(run_dir) / r.value("dir", ""), r.value("repeat", -1), r.value("identity", "")));
    }
  } else {
    for (const RunFolder& f : listRunFolders(run_dir)) {
      note(f.dataset, f.pipeline);
      cells[{f.dataset, f.pipeline}].runs.push_back(readRun(f.path, repeatOf(f.name), ""));
    }
  }
  if (revisions.size() > 1) {
    std::string list;
    for (const auto& v : revisions) list += (list.empty() ? "" : ", ") + v;
    problems.push_back("runs from different harness revisions in one folder: " + list);
  }
  if (configs.size() > 1) problems.push_back("runs made with " + std::to_string(configs.size()) + " different configs in one folder");
  nlohmann::json out;
  out["run_dir"] = run_dir;
  out["datasets"] = orderFrom(manifest, "datasets", datasets);
  out["pipelines"] = orderFrom(manifest, "pipelines", pipelines);
  out["problems"] = problems;
  nlohmann::json rows = nlohmann::json::array();
  for (const std::string ds : out["datasets"])
    for (const std::string pl : out["pipelines"]) {
      const auto it = cells.find({ds, pl});
      if (it == cells.end()) continue;
      nlohmann::json row = {{"dataset", ds}, {"pipeline", pl}, {"runs", it->second.runs.size()}};
      int ok = 0, missing = 0;
      nlohmann::json failures = nlohmann::json::array(), diverged = nlohmann::json::array(), warnings = nlohmann::json::array();
      nlohmann::json partial = nlohmann::json::array(), registered_frames = nlohmann::json::array(), reused = nlohmann::json::array();
      long expected_frames = 0;
      std::map<std::string, std::vector<double>> values;
      for (const auto& r : it->second.runs) {
        for (const char* k : {"sweep", "perturbation"})
          if (!row.contains(k) && r.contains(k) && r[k].is_object()) row[k] = r[k];
        if (r.contains("reused") && r["reused"].is_object())  // a recorded run put back (reuse: true): said with the row
          reused.push_back({{"repeat", r.value("repeat", -1)},
                            {"from", r["reused"].value("run_dir", std::string()) + " of " + r["reused"].value("results_folder", std::string()) +
                                         " (" + r["reused"].value("session_started_utc", std::string()) + ", revision " +
                                         r["reused"].value("revision", std::string()) + ")"}});
        if (r.value("status", "") != "ok") {
          std::string error = r.value("error", "unknown");
          // The last words of the program itself say more than its exit code.
          if (r.contains("stderr_tail") && r["stderr_tail"].is_string()) {
            const std::string last = lastLine(r["stderr_tail"].get<std::string>());
            if (!last.empty() && error.find(last) == std::string::npos) error += " (stderr: " + clip(last, 160) + ")";
          }
          failures.push_back({{"repeat", r.value("repeat", -1)}, {"error", error}});
          missing += r.value("missing", false) ? 1 : 0;
          continue;
        }
        ++ok;
        if (r.contains("diverged") && r["diverged"].is_string()) diverged.push_back({{"repeat", r.value("repeat", -1)}, {"reason", r["diverged"]}});
        if (r.contains("partial") && r["partial"].is_string()) partial.push_back({{"repeat", r.value("repeat", -1)}, {"reason", r["partial"]}});
        // The frames it registered of those asked for: shown next to every error of the cell.
        static const nlohmann::json::json_pointer kMatched("/eval/registered/matched_frames"), kExpected("/eval/registered/expected_frames");
        if (r.contains(kMatched) && r[kMatched].is_number_integer() && r.contains(kExpected) && r[kExpected].is_number_integer()) {
          registered_frames.push_back(r[kMatched]);
          expected_frames = std::max(expected_frames, r[kExpected].get<long>());
        }
        // What the evaluator warns of (rotation errors that are mostly a constant): kept with the row.
        static const nlohmann::json::json_pointer kWarnings("/eval/warnings");
        if (r.contains(kWarnings) && r[kWarnings].is_array())
          for (const auto& w : r[kWarnings])
            if (w.is_string()) warnings.push_back({{"repeat", r.value("repeat", -1)}, {"warning", w}});
        for (const MetricDef& m : summaryMetrics()) {
          const nlohmann::json::json_pointer ptr(m.pointer);
          if (r.contains(ptr) && r[ptr].is_number()) values[m.key].push_back(r[ptr].get<double>());
        }
      }
      row["ok"] = ok;
      row["missing"] = missing;
      row["failures"] = failures;
      row["diverged"] = diverged;
      row["partial"] = partial;
      row["warnings"] = warnings;
      row["reused"] = reused;
      if (!registered_frames.empty()) row["frames"] = {{"expected", expected_frames}, {"registered", registered_frames}};
      nlohmann::json metrics = nlohmann::json::object();
      for (const auto& [key, v] : values) {
        double mean = 0;
        for (double x : v) mean += x;
        mean /= static_cast<double>(v.size());
        double var = 0;
        for (double x : v) var += (x - mean) * (x - mean);
        const double std = v.size() > 1 ? std::sqrt(var / static_cast<double>(v.size() - 1)) : 0.0;  // sample std
        metrics[key] = {{"mean", mean}, {"std", std}, {"n", v.size()}, {"values", v}};
      }
      row["metrics"] = metrics;
      rows.push_back(row);
    }
  out["rows"] = rows;
  return out;
}

namespace {
// A Markdown table of `rows` over the metric columns `cols` (with "ok/runs" when with_ok).
void markdownTable(std::ostream& o, const std::vector<const nlohmann::json*>& rows, const std::vector<std::string>& cols, bool with_ok) {
  o << "| dataset | pipeline |" << (with_ok ? " ok/runs |" : "");
  for (const std::string& c : cols) {
    const MetricDef& m = *findMetric(c);
    o << " " << m.title << (m.unit.empty() ? "" : " (" + m.unit + ")") << " |";
  }
  o << "\n|---|---|" << (with_ok ? "---|" : "");
  for (std::size_t i = 0; i < cols.size(); ++i) o << "---:|";
  o << "\n";
  for (const nlohmann::json* row : rows) {
    o << "| " << (*row)["dataset"].get<std::string>() << " | " << (*row)["pipeline"].get<std::string>() << " |";
    if (with_ok) o << " " << (*row)["ok"].get<int>() << "/" << (*row)["runs"].get<int>() << " |";
    for (const std::string& c : cols) o << " " << cellText(*row, *findMetric(c)) << " |";
    o << "\n";
  }
}
}  // namespace

const nlohmann::json* summaryRow(const nlohmann::json& s, const std::string& d, const std::string& p) {
  for (const auto& r : s.at("rows"))
    if (r.at("dataset") == d && r.at("pipeline") == p) return &r;
  return nullptr;
}

std::string cellStatus(const nlohmann::json& row) {
  const int ok = row.value("ok", 0), runs = row.value("runs", 0);
  if (ok == 0) return "FAILED";
  std::string status = ok < runs ? std::to_string(runs - ok) + " FAILED" : "";
  for (const auto& [list, word] : {std::pair<const char*, const char*>{"partial", " PARTIAL"}, {"diverged", " DIVERGED"}}) {
    const nlohmann::json marked = row.value(list, nlohmann::json::array());
    if (marked.is_array() && !marked.empty()) status += (status.empty() ? "" : ", ") + std::to_string(marked.size()) + word;
  }
  return status.empty() ? "ok" : status;
}

CellCompleteness completenessOf(const nlohmann::json& row) {
  CellCompleteness c;
  c.ok = row.value("ok", 0);
  c.runs = row.value("runs", 0);
  if (c.ok == 0) return c;
  static const nlohmann::json::json_pointer kShare("/metrics/registered/mean"), kFrames("/frames/registered"), kExpected("/frames/expected");
  if (row.contains(kShare) && row[kShare].is_number()) c.share = row[kShare].get<double>();
  if (row.contains(kFrames) && row[kFrames].is_array() && !row[kFrames].empty() && row.contains(kExpected) && row[kExpected].is_number_integer()) {
    c.expected = row[kExpected].get<long>();
    c.registered_min = c.registered_max = row[kFrames][0].get<long>();
    for (const auto& n : row[kFrames]) {
      c.registered_min = std::min(c.registered_min, n.get<long>());
      c.registered_max = std::max(c.registered_max, n.get<long>());
    }
  }
  return c;
}

std::string completenessText(const CellCompleteness& c) {
  if (c.ok == 0) return "";
  std::string t;
  if (c.expected > 0)
    t = (c.registered_min == c.registered_max ? std::to_string(c.registered_min)
                                              : std::to_string(c.registered_min) + "-" + std::to_string(c.registered_max)) +
        "/" + std::to_string(c.expected);
  else if (c.hasShare())
    t = "registered " + fmt(c.share, 3);
  if (c.ok < c.runs) t += (t.empty() ? "" : "; ") + std::to_string(c.ok) + " of " + std::to_string(c.runs) + " repeats";
  return t;
}

std::string summaryMarkdown(const nlohmann::json& s) {
  static const std::vector<std::string> cols = {"registered",        "last_translation", "last_rotation",   "pairwise_translation",
                                                "pairwise_rotation", "ate_rmse",         "rpe_translation", "rpe_rotation",
                                                "c2m_within_0.1",    "c2m_mean",         "wall_time",       "peak_rss"};
  // The model-aided tracker's rows get a table of their own: what the aiding buys.
  static const std::vector<std::string> tracker_cols = {"model_tracked",      "losses",         "corrections", "ms_per_frame",
                                                        "model_ms_per_frame", "vo_ms_per_frame"};
  std::ostringstream o;
  o << "# Summary: " << s["run_dir"].get<std::string>() << "\n\nMean over successful repeats (± sample std when more than one).\n\n";
  std::vector<const nlohmann::json*> all, tracker;
  for (const auto& row : s["rows"]) {
    all.push_back(&row);
    if (row["metrics"].contains("model_tracked")) tracker.push_back(&row);
  }
  markdownTable(o, all, cols, true);
  if (!tracker.empty()) {
    o << "\n## Model-aided tracking\n\n";
    markdownTable(o, tracker, tracker_cols, false);
  }
  // One list per kind of note on the repeats: failed, diverged, warned of.
  const auto notes = [&](const char* list, const char* text, const char* heading) {
    bool any = false;
    for (const auto& row : s["rows"])
      for (const auto& n : row.value(list, nlohmann::json::array())) {
        if (!any) o << "\n## " << heading << "\n\n";
        any = true;
        const std::string t = mdText(n.value(text, std::string()));
        o << "- " << row["dataset"].get<std::string>() << " / " << row["pipeline"].get<std::string>() << " #" << n.value("repeat", -1) << ": " << t
          << "\n";
      }
  };
  notes("failures", "error", "Failed runs");
  notes("partial", "reason", "Partial runs (too little to align: numbers kept, marked PARTIAL, never the best)");
  notes("diverged", "reason", "Diverged runs (numbers kept, marked DIVERGED)");
  notes("warnings", "warning", "Warnings (numbers kept; read them with the warning)");
  notes("reused", "from", "Reused runs (reuse: true: a recorded run of the same identity and tools, not run again)");
  for (const auto& p : s["problems"]) o << "\n- problem: " << mdText(p.get<std::string>()) << "\n";
  return o.str();
}

std::string summaryCsv(const nlohmann::json& s) {
  std::ostringstream o;
  o << "dataset,pipeline,runs,ok,partial,diverged,frames_expected,frames_registered_min,frames_registered_max";
  for (const MetricDef& m : summaryMetrics()) o << "," << m.key << "," << m.key << "_std";
  o << "\n";
  for (const auto& row : s["rows"]) {
    const CellCompleteness c = completenessOf(row);
    o << row["dataset"].get<std::string>() << "," << row["pipeline"].get<std::string>() << "," << row["runs"].get<int>() << ","
      << row["ok"].get<int>() << "," << row.value("partial", nlohmann::json::array()).size() << ","
      << row.value("diverged", nlohmann::json::array()).size() << ",";
    if (c.expected > 0)
      o << c.expected << "," << c.registered_min << "," << c.registered_max;
    else
      o << ",,";  // not recorded: empty, never zero
    for (const MetricDef& m : summaryMetrics()) {
      if (row["metrics"].contains(m.key)) {
        char b[64];
        std::snprintf(b, sizeof b, ",%.10g,%.10g", row["metrics"][m.key]["mean"].get<double>(), row["metrics"][m.key]["std"].get<double>());
        o << b;
      } else {
        o << ",,";  // failed or not measured: empty, never zero
      }
    }
    o << "\n";
  }
  return o.str();
}

std::string paperTablesMarkdown(const nlohmann::json& s) {
  std::vector<std::string> keys;
  for (const MetricDef& m : summaryMetrics()) keys.push_back(m.key);
  ModelOptions o;
  o.keys = keys;
  return metricTablesMarkdown(buildReport(s, o));
}

nlohmann::json writeSummary(const std::string& run_dir) {
  const nlohmann::json s = collectSummary(run_dir);
  writeJsonFile((fs::path(run_dir) / "summary.json").string(), s, 2);
  writeFileAtomic((fs::path(run_dir) / "summary.csv").string(), summaryCsv(s));
  writeFileAtomic((fs::path(run_dir) / "summary.md").string(), summaryMarkdown(s));
  writeFileAtomic((fs::path(run_dir) / "tables.md").string(), paperTablesMarkdown(s));
  writeHtmlReport(run_dir, s);  // last: the text tables are written even when the page cannot be
  return s;
}

}  // namespace bench
