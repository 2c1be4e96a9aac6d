#include "src/db/results_db.h"

#include <chrono>
#include <ctime>
#include <filesystem>

#include "src/db/schema.h"
#include "src/io/json_file.h"
#include "src/results/metric_defs.h"
#include "src/results/run_folder.h"
#include "src/util/error.h"
#include "src/util/text.h"

namespace bench {
namespace fs = std::filesystem;

std::string defaultDatabasePath(const std::string& output_root) { return (fs::path(output_root) / "bench.db").string(); }

namespace {

std::string fileTimeUtc(const fs::path& p) {
  const auto ft = fs::last_write_time(p);
  const auto sys =
      std::chrono::time_point_cast<std::chrono::system_clock::duration>(ft - fs::file_time_type::clock::now() + std::chrono::system_clock::now());
  return utcTimestamp(std::chrono::system_clock::to_time_t(sys));
}

// Every number of a metrics.json by its JSON pointer; arrays (histograms, matrices) stay in the
// recorded file only.
void flatten(const nlohmann::json& j, const std::string& at, std::vector<std::pair<std::string, double>>& out) {
  if (j.is_object()) {
    for (auto it = j.begin(); it != j.end(); ++it) {
      std::string key = it.key();
      std::string escaped;  // RFC 6901: ~ as ~0, / as ~1
      for (char c : key) escaped += c == '~' ? "~0" : (c == '/' ? "~1" : std::string(1, c));
      flatten(*it, at + "/" + escaped, out);
    }
  } else if (j.is_number()) {
    out.emplace_back(at, j.get<double>());
  }
}

std::string text(const nlohmann::json& j, const char* key) {
  const auto it = j.find(key);
  return it != j.end() && it->is_string() ? it->get<std::string>() : std::string();
}

std::string machineText(const nlohmann::json& m) {
  if (!m.is_object()) return "";
  std::string s = text(m, "host");
  const std::string cpu = text(m, "cpu");
  if (!cpu.empty())
    s += " (" + cpu + (m.contains("cores") && m["cores"].is_number() ? ", " + std::to_string(m["cores"].get<int>()) + " cores" : "") + ")";
  return s;
}

nlohmann::json readOptional(const fs::path& p) {
  if (!fs::exists(p)) return nlohmann::json::object();
  try {
    return readJsonFile(p.string());
  } catch (const std::exception&) {
    return nlohmann::json::object();
  }
}

}  // namespace

ResultsDb::ResultsDb(const std::string& path, SqliteDb::Mode mode) : db_(path, mode) {}

std::unique_ptr<ResultsDb> ResultsDb::openForWriting(const std::string& path) {
  if (!fs::path(path).parent_path().empty() && !fs::is_directory(fs::path(path).parent_path())) fs::create_directories(fs::path(path).parent_path());
  std::unique_ptr<ResultsDb> r(new ResultsDb(path, SqliteDb::Mode::ReadWrite));
  requireWritableSchema(r->db_);  // before anything is changed in a file that may not be ours
  r->db_.useWriteAheadLog();
  migrateSchema(r->db_);
  r->refreshMetricKeys();
  return r;
}

std::unique_ptr<ResultsDb> ResultsDb::openForReading(const std::string& path) {
  std::unique_ptr<ResultsDb> r(new ResultsDb(path, SqliteDb::Mode::ReadOnly));
  requireReadableSchema(r->db_);
  return r;
}

void ResultsDb::refreshMetricKeys() {
  Transaction t(db_);
  db_.exec("DELETE FROM metric_keys");
  Statement ins(db_, "INSERT INTO metric_keys(key, pointer, title, unit, higher_is_better, gate) VALUES(?, ?, ?, ?, ?, ?)");
  for (const MetricDef& m : summaryMetrics()) {
    const char* gate = gateName(m.gate);
    ins.bind(1, m.key).bind(2, m.pointer).bind(3, m.title).bind(4, m.unit).bind(5, m.higher_is_better ? 1 : 0).bind(6, std::string(gate));
    ins.step();
    ins.reset();
  }
  t.commit();
}

ImportResult ResultsDb::importFolder(const std::string& results_folder) {
  ImportResult res;
  const fs::path folder = fs::absolute(results_folder).lexically_normal();
  const fs::path manifest_file = folder / "manifest.json";
  if (!fs::exists(manifest_file)) throw Error(results_folder + ": not a results folder (no manifest.json; `bench run CONFIG` makes one)");
  nlohmann::json manifest;
  try {
    manifest = readJsonFile(manifest_file.string());
  } catch (const std::exception& e) {
    throw Error(manifest_file.string() + ": unreadable manifest: " + e.what());
  }
  if (!manifest.is_object()) throw Error(manifest_file.string() + ": not a manifest (not a JSON object)");
  const std::string folder_text = folder.string();
  const std::string started = manifest.contains("started_utc") && manifest["started_utc"].is_string() ? manifest["started_utc"].get<std::string>()
                                                                                                      : fileTimeUtc(manifest_file);
  const std::string revision = manifest.contains("versions") && manifest["versions"].is_object() ? text(manifest["versions"], "git_revision") : "";
  const std::string name = text(manifest, "name").empty() ? folder.filename().string() : text(manifest, "name");

  Statement seen(db_, "SELECT 1 FROM runs WHERE results_folder = ? AND run_dir = ? AND content_hash = ?");
  for (const RunFolder& f : listRunFolders(folder_text)) {
    const fs::path dir(f.path);
    const std::string rel = fs::relative(dir, folder).string();
    std::string raw;
    nlohmann::json m;
    try {
      raw = readFile((dir / "metrics.json").string());
      m = nlohmann::json::parse(raw);
      if (!m.is_object()) throw Error("not a JSON object");
    } catch (const std::exception& e) {
      res.skipped.push_back(rel + ": metrics.json unreadable: " + clip(e.what(), 200));
      continue;
    }
    const std::string content = hashText(raw);
    seen.bind(1, folder_text).bind(2, rel).bind(3, content);
    const bool known = seen.step();
    seen.reset();
    if (known) {
      ++res.already;
      continue;
    }
    if (m.contains("reused")) {  // a recorded run put back (bench run, reuse: true): recorded once, as the run it is
      ++res.reused;
      continue;
    }
    const nlohmann::json id = m.contains("identity") && m["identity"].is_object() ? m["identity"] : nlohmann::json::object();
    const nlohmann::json timing = m.contains("timing") && m["timing"].is_object() ? m["timing"] : nlohmann::json::object();
    std::vector<std::pair<std::string, double>> figures;
    flatten(m, "", figures);

    Transaction t(db_);
    {
      Statement s(db_,
                  "INSERT OR IGNORE INTO sessions(results_folder, name, started_utc, revision, machine, config_hash, manifest) "
                  "VALUES(?, ?, ?, ?, ?, ?, ?)");
      s.bind(1, folder_text).bind(2, name).bind(3, started).bind(4, revision).bind(5, machineText(manifest.value("machine", nlohmann::json())));
      s.bind(6, text(manifest, "config_hash")).bind(7, jsonText(manifest, -1));
      s.step();
    }
    long long session = 0;
    {
      Statement q(db_, "SELECT id FROM sessions WHERE results_folder = ? AND started_utc = ?");
      q.bind(1, folder_text).bind(2, started);
      if (!q.step()) throw Error(db_.path() + ": the session of " + folder_text + " was not recorded");
      session = q.integer(0);
    }
    const std::string id_dataset = text(id, "dataset"), id_data = text(id, "data"), id_pipeline = text(id, "pipeline"),
                      id_eval = text(id, "evaluation");
    Statement r(db_,
                "INSERT INTO runs(session_id, results_folder, run_dir, dataset, pipeline, dataset_type, pipeline_type, repeat, seed, identity, "
                "id_dataset, id_data, id_pipeline, id_evaluation, revision, cell_identity, status, reason, diverged, partial, wall_s, cpu_s, "
                "peak_rss_mb, finished_utc, content_hash, metrics, spec, versions, recorded_utc) "
                "VALUES(?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?)");
    struct Binder {  // binds the next parameter, in order
      Statement& st;
      int k = 1;
      Binder& operator()(const std::string& v) { return st.bind(k++, v), *this; }
      Binder& operator()(long long v) { return st.bind(k++, v), *this; }
      Binder& real(const nlohmann::json& j, const char* key) {
        if (j.contains(key) && j[key].is_number())
          st.bind(k++, j[key].get<double>());
        else
          st.bindNull(k++);
        return *this;
      }
    } bind{r};
    auto integer = [&](const char* key) { return m.contains(key) && m[key].is_number_integer() ? m[key].get<long long>() : 0LL; };
    const std::string status = text(m, "status").empty() ? "failed" : text(m, "status");
    bind(session)(folder_text)(rel);
    bind(text(m, "dataset").empty() ? f.dataset : text(m, "dataset"))(text(m, "pipeline").empty() ? f.pipeline : text(m, "pipeline"));
    bind(text(m, "dataset_type"))(text(m, "pipeline_type"))(integer("repeat"))(integer("seed"));
    bind(text(id, "hash"))(id_dataset)(id_data)(id_pipeline)(id_eval)(text(id, "revision").empty() ? revision : text(id, "revision"));
    bind(hashText(id_dataset + "/" + id_data + "/" + id_pipeline + "/" + id_eval));
    bind(status)(status == "ok" ? std::string() : (text(m, "error").empty() ? std::string("no reason recorded") : text(m, "error")));
    bind(text(m, "diverged"))(text(m, "partial"));
    bind.real(timing, "wall_s").real(timing, "cpu_s").real(timing, "peak_rss_mb");
    bind(text(m, "finished_utc").empty() ? fileTimeUtc(dir / "metrics.json") : text(m, "finished_utc"));
    bind(content)(raw)(jsonText(readOptional(dir / "spec.json"), -1))(jsonText(readOptional(dir / "versions.json"), -1));
    bind(utcTimestamp(std::time(nullptr)));
    r.step();
    const long long run = db_.lastInsertId();
    Statement fig(db_, "INSERT OR REPLACE INTO figures(run_id, pointer, value) VALUES(?, ?, ?)");
    for (const auto& [pointer, value] : figures) {
      fig.bind(1, run).bind(2, pointer).bind(3, value);
      fig.step();
      fig.reset();
    }
    t.commit();
    ++res.added;
  }
  return res;
}

std::vector<StoredRun> ResultsDb::runs(const std::string& dataset, const std::string& pipeline) const {
  std::string sql =
      "SELECT r.id, r.session_id, s.started_utc, s.name, r.results_folder, r.run_dir, r.dataset, r.pipeline, r.dataset_type, r.pipeline_type, "
      "r.repeat, r.seed, r.identity, r.cell_identity, r.revision, s.machine, r.status, r.reason, r.diverged, r.partial, r.finished_utc, r.spec, "
      "r.versions FROM runs r JOIN sessions s ON s.id = r.session_id";
  if (!dataset.empty() || !pipeline.empty()) sql += " WHERE r.dataset = ?1 AND r.pipeline = ?2";
  sql += " ORDER BY s.started_utc, s.id, r.dataset, r.pipeline, r.repeat, r.finished_utc, r.id";
  Statement q(db_, sql);
  if (!dataset.empty() || !pipeline.empty()) q.bind(1, dataset).bind(2, pipeline);
  std::vector<StoredRun> out;
  std::map<long long, std::size_t> at;
  while (q.step()) {
    StoredRun r;
    int c = 0;
    r.id = q.integer(c++);
    r.session = q.integer(c++);
    r.started_utc = q.text(c++);
    r.name = q.text(c++);
    r.results_folder = q.text(c++);
    r.run_dir = q.text(c++);
    r.dataset = q.text(c++);
    r.pipeline = q.text(c++);
    r.dataset_type = q.text(c++);
    r.pipeline_type = q.text(c++);
    r.repeat = static_cast<int>(q.integer(c++));
    r.seed = q.integer(c++);
    r.identity = q.text(c++);
    r.cell_identity = q.text(c++);
    r.revision = q.text(c++);
    r.machine = q.text(c++);
    r.status = q.text(c++);
    r.reason = q.text(c++);
    r.diverged = q.text(c++);
    r.partial = q.text(c++);
    r.finished_utc = q.text(c++);
    r.spec = nlohmann::json::parse(q.text(c++), nullptr, false);
    r.versions = nlohmann::json::parse(q.text(c++), nullptr, false);
    at[r.id] = out.size();
    out.push_back(std::move(r));
  }
  // The summary's figures of those runs, by key.
  std::string fsql = "SELECT f.run_id, k.key, f.value FROM figures f JOIN metric_keys k ON k.pointer = f.pointer JOIN runs r ON r.id = f.run_id";
  if (!dataset.empty() || !pipeline.empty()) fsql += " WHERE r.dataset = ?1 AND r.pipeline = ?2";
  Statement fq(db_, fsql);
  if (!dataset.empty() || !pipeline.empty()) fq.bind(1, dataset).bind(2, pipeline);
  while (fq.step()) {
    const auto it = at.find(fq.integer(0));
    if (it != at.end()) out[it->second].figures[fq.text(1)] = fq.real(2);
  }
  return out;
}

}  // namespace bench
