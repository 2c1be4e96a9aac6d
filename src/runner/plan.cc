#include "src/runner/plan.h"

#include <cstdio>
#include <filesystem>
#include <set>

#include "pipelines/pipeline_types.h"
#include "src/io/json_file.h"
#include "src/runner/identity.h"
#include "src/runner/versions.h"
#include "src/util/text.h"

namespace bench {
namespace fs = std::filesystem;

std::string cellDir(const RunConfig& c, const std::string& dataset, const std::string& pipeline, int repeat) {
  return (fs::path(c.runDir()) / "runs" / dataset / pipeline / ("rep-" + std::to_string(repeat))).string();
}

std::vector<PlannedRun> planRuns(const RunConfig& cfg, int default_threads, const std::map<std::string, std::string>& fingerprints) {
  std::vector<PlannedRun> runs;
  for (int rep = 0; rep < cfg.repeats; ++rep)
    for (const auto& d : cfg.datasets)
      for (const auto& p : cfg.pipelines) {
        if (!p.runsOn(d.name)) continue;
        PlannedRun r;
        r.spec.dataset = d;
        r.spec.pipeline = p;
        r.spec.repeat = rep;
        r.spec.seed = cfg.seed + static_cast<unsigned>(rep);
        r.spec.threads = p.threads > 0 ? p.threads : (cfg.threads > 0 ? cfg.threads : std::max(1, default_threads));
        r.spec.timeout = p.timeout > 0 ? p.timeout : cfg.timeout;
        r.spec.eval = cfg.eval;
        const auto fp = fingerprints.find(d.name);
        if (fp != fingerprints.end()) r.spec.data_fingerprint = fp->second;
        r.dir = cellDir(cfg, d.name, p.name, rep);
        r.index = static_cast<int>(runs.size()) + 1;
        runs.push_back(std::move(r));
      }
  return runs;
}

MatrixPipelines matrixPipelines(const RunConfig& cfg) {
  MatrixPipelines made;
  for (const auto& p : cfg.pipelines) made[p.name] = p.checked ? p.checked : checkPipeline(p.type, Params(p.params, "pipeline.params"));
  return made;
}

nlohmann::json matrixVersions(const RunConfig& cfg, const MatrixPipelines& made) {
  nlohmann::json versions = harnessVersions();
  // The tools each pipeline drives, as the pipeline itself names them (once per type and binary:
  // a sweep of one program asks it once). Two binaries of one tool are both named.
  std::set<std::string> asked;
  for (const auto& p : cfg.pipelines) {
    const std::string key = p.type + "\n" + p.params.value("binary", std::string());
    if (!asked.insert(key).second) continue;
    const nlohmann::json tools = made.at(p.name)->toolVersions();
    for (const auto& [tool, version] : tools.items()) {
      if (!versions.contains(tool))
        versions[tool] = version;
      else if (versions[tool] != version)
        versions[tool + " (" + p.name + ")"] = version;
    }
  }
  return versions;
}

nlohmann::json matrixManifest(const RunConfig& cfg, const nlohmann::json& versions, const std::vector<PlannedRun>& runs) {
  nlohmann::json m = {{"name", cfg.name},
                      {"started_utc", utcTimestamp(std::time(nullptr))},
                      {"config_file", cfg.file},
                      {"config_hash", hashText(cfg.text)},
                      {"versions", versions},
                      {"packages", packageVersions()},
                      {"machine", machineInfo()},
                      {"repeats", cfg.repeats},
                      {"evaluation", evalOptionsToJson(cfg.eval)}};
  for (const auto& d : cfg.datasets) m["datasets"].push_back(d.name);
  for (const auto& p : cfg.pipelines) m["pipelines"].push_back(p.name);
  nlohmann::json seeds = nlohmann::json::array(), planned = nlohmann::json::array();
  for (const PlannedRun& r : runs) {
    seeds.push_back({{"dataset", r.spec.dataset.name}, {"pipeline", r.spec.pipeline.name}, {"repeat", r.spec.repeat}, {"seed", r.spec.seed}});
    planned.push_back({{"dataset", r.spec.dataset.name},
                       {"pipeline", r.spec.pipeline.name},
                       {"repeat", r.spec.repeat},
                       {"dir", fs::relative(r.dir, cfg.runDir()).string()},
                       {"identity", runIdentity(r.spec)["hash"]}});
  }
  m["seeds"] = seeds;
  m["runs"] = planned;
  return m;
}

}  // namespace bench
