#include "src/db/reuse.h"

#include <unistd.h>

#include <filesystem>

#include "src/io/json_file.h"
#include "src/util/error.h"
#include "src/util/text.h"

namespace bench {
namespace fs = std::filesystem;

namespace {
std::string field(const nlohmann::json& j, const char* key) {
  if (!j.contains(key)) return "";
  return j[key].is_string() ? j[key].get<std::string>() : j[key].dump();
}

bool sameTools(const nlohmann::json& recorded, const nlohmann::json& now) {
  if (!recorded.is_object()) return false;
  for (const auto& [k, v] : recorded.items()) {
    if (k == "git_revision") continue;
    if (!now.contains(k) || now[k] != v) return false;
  }
  return true;
}
}  // namespace

std::optional<ReusedRun> reuseRecordedRun(const ResultsDb& db, const std::string& dataset, const std::string& pipeline,
                                          const nlohmann::json& identity, const nlohmann::json& versions, const std::string& dir) {
  if (fs::exists(dir)) throw Error(dir + ": a run folder is there already; a recorded run is put back only where none is");
  Statement q(db.sql(),
              "SELECT r.results_folder, r.run_dir, s.started_utc, r.revision, r.metrics, r.spec, r.versions FROM runs r JOIN sessions s ON "
              "s.id = r.session_id WHERE r.id_dataset = ? AND r.id_data = ? AND r.id_pipeline = ? AND r.id_evaluation = ? AND r.seed = ? "
              "AND r.dataset = ? AND r.pipeline = ? "
              "ORDER BY s.started_utc DESC, r.finished_utc DESC, r.id DESC");
  q.bind(1, field(identity, "dataset")).bind(2, field(identity, "data")).bind(3, field(identity, "pipeline")).bind(4, field(identity, "evaluation"));
  q.bind(5, static_cast<long long>(identity.value("seed", 0LL))).bind(6, dataset).bind(7, pipeline);
  while (q.step()) {
    const nlohmann::json recorded_versions = nlohmann::json::parse(q.text(6), nullptr, false);
    if (!sameTools(recorded_versions, versions)) continue;  // another program made it: not this run
    nlohmann::json metrics = nlohmann::json::parse(q.text(4), nullptr, false);
    if (!metrics.is_object()) continue;
    const std::string folder = q.text(0), run_dir = q.text(1), started = q.text(2), revision = q.text(3);
    ReusedRun r;
    r.from = run_dir + " of " + folder + " (" + started + ", revision " + revision + ")";
    metrics["reused"] = {{"results_folder", folder},
                         {"run_dir", run_dir},
                         {"session_started_utc", started},
                         {"revision", revision},
                         {"identity", metrics.value("identity", nlohmann::json::object())}};
    metrics["identity"] = identity;
    // Into a folder of its own first, then renamed: a reader never sees half a run.
    const fs::path tmp = fs::path(dir).string() + ".reuse-" + std::to_string(::getpid());
    fs::remove_all(tmp);
    fs::create_directories(tmp);
    const fs::path original = fs::path(folder) / run_dir;
    if (fs::is_directory(original)) {
      for (const auto& e : fs::directory_iterator(original)) {
        const std::string n = e.path().filename().string();
        if (n == "metrics.json" || n == "spec.json" || n == "versions.json") continue;
        fs::copy(e.path(), tmp / n, fs::copy_options::recursive);
      }
      r.files = true;
    }
    metrics["reused"]["files"] = r.files ? "copied from the original run folder" : "not kept (the original run folder is gone): the figures only";
    writeJsonFile((tmp / "spec.json").string(), nlohmann::json::parse(q.text(5), nullptr, false), 2);
    writeJsonFile((tmp / "versions.json").string(), recorded_versions, 2);
    writeJsonFile((tmp / "metrics.json").string(), metrics, 2);
    fs::create_directories(fs::path(dir).parent_path());
    fs::rename(tmp, dir);
    return r;
  }
  return std::nullopt;
}

}  // namespace bench
