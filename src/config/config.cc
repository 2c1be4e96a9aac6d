#include "src/config/config.h"

#include <algorithm>
#include <filesystem>
#include <cctype>
#include <map>
#include <set>
#include <thread>

#include "datasets/dataset_types.h"
#include "pipelines/pipeline_types.h"
#include "src/data/catalog.h"
#include "src/data/data_paths.h"
#include "src/geo/georef.h"
#include "src/io/output_path.h"
#include "src/config/dataset_options.h"
#include "src/config/sweep.h"
#include "src/io/yaml_reader.h"
#include "src/util/error.h"
#include "src/util/parallel.h"
#include "src/util/text.h"

namespace bench {
namespace {
namespace fs = std::filesystem;

constexpr long long kMaxSeed = 4294967295LL;      // seeds are unsigned 32-bit
constexpr double kMaxTimeout = 30.0 * 24 * 3600;  // a month, in seconds

DatasetSpec parseDataset(const YamlReader& r, const RunConfig& cfg) {
  DatasetSpec d = readDatasetEntry(r);  // src/config/dataset_options.cc: every key
  // Generated data of its own per options: two configs with one dataset name but other options
  // never regenerate each other's data.
  if (d.type == "synthetic" && d.path.empty())
    d.path = (fs::path(cfg.output) / "_data" / (d.name + "-" + hashText(d.synthetic.toJson().dump()).substr(0, 12))).string();
  try {
    d.validate();
  } catch (const Error& e) {
    throw InputError(r.line(""), "", e.what());
  }
  return d;
}

// A dataset entry; with perturb:, one dataset per perturbation level (datasets/perturbation.h),
// each perturbed on load with the config's seed.
std::vector<DatasetSpec> parseDatasets(const YamlReader& r, const RunConfig& cfg) {
  const DatasetSpec d = parseDataset(r, cfg);
  if (!r.has("perturb")) {
    if (r.has("perturb_mode")) r.fail("perturb_mode", "goes with perturb:");
    return {d};
  }
  const YamlReader pr = r.child("perturb");
  if (!pr.isMap()) r.fail("perturb", "must be a mapping of perturbation: [levels] (" + perturbAxisNames() + ")");
  const std::string mode = r.text("perturb_mode", "each");
  if (mode != "each" && mode != "grid")
    r.fail("perturb_mode", "must be each (one axis at a time, the robustness curves) or grid (every combination)");
  std::vector<nlohmann::json> levels;
  try {
    levels = perturbationLevels(pr.toJson(), mode == "grid");
  } catch (const OptionError& e) {
    pr.fail(e.key(), e.what());
  } catch (const std::invalid_argument& e) {
    r.fail("perturb", e.what());
  }
  std::vector<DatasetSpec> out;
  for (const nlohmann::json& l : levels) {
    DatasetSpec q = d;
    q.name = perturbationName(d.name, l);
    q.perturb_base = d.name;
    q.perturb_levels = l;
    for (const auto& [k, v] : l.items()) q.perturb.set(k, v.get<double>());  // checked by perturbationLevels
    q.perturb.seed = cfg.seed;
    try {
      q.validate();
    } catch (const Error& e) {
      r.fail("perturb", e.what());
    }
    out.push_back(std::move(q));
  }
  return out;
}

// One pipeline entry; with sweep: or zip:, one pipeline per combination of parameters.
std::vector<PipelineSpec> parsePipeline(const YamlReader& r) {
  r.allowKeys({"name", "type", "params", "threads", "timeout", "only", "sweep", "zip", "reuse"});
  PipelineSpec p;
  p.name = r.requiredText("name");
  if (!isSafeName(p.name)) r.fail("name", "may hold only letters, digits and _ . + -");
  p.type = r.requiredText("type");
  if (!isKnownPipelineType(p.type)) r.fail("type", "unknown pipeline type '" + p.type + "' (" + knownPipelineTypes() + ")");
  p.threads = static_cast<int>(r.integer("threads", 0, 0, maxThreads()));
  p.timeout = r.number("timeout", 0);
  if (p.timeout < 0 || p.timeout > kMaxTimeout)
    r.fail("timeout", "must be positive seconds, at most " + std::to_string(static_cast<long>(kMaxTimeout)));
  p.reuse = r.boolean("reuse", false);
  if (r.has("only")) {
    const YamlReader o = r.child("only");
    if (!o.isSequence()) r.fail("only", "must be a list of dataset names");
    p.only = r.texts("only");
  }
  std::map<std::string, SourceLine> lines;
  if (r.has("params")) {
    const YamlReader pr = r.child("params");
    if (!pr.isMap()) r.fail("params", "must be a mapping of option: value");
    p.params = pr.toJson();
    lines = pr.keyLines();
  }
  if (!r.has("sweep") && !r.has("zip")) {
    // Checked by the type's table: unknown options, wrong types and ranges fail here, with lines.
    p.checked = checkPipeline(p.type, Params(p.params, r.keyPath("params"), lines, r.line("params")));
    return {p};
  }
  nlohmann::json grid = nlohmann::json::object(), zip = nlohmann::json::object();
  for (const char* key : {"sweep", "zip"}) {
    if (!r.has(key)) continue;
    const YamlReader s = r.child(key);
    if (!s.isMap()) r.fail(key, "must be a mapping of option: [values]");
    for (const auto& [k, l] : s.keyLines()) lines[k] = l;
    (std::string(key) == "sweep" ? grid : zip) = s.toJson();
  }
  for (const auto* g : {&grid, &zip})
    for (const auto& [k, v] : g->items())
      if (p.params.contains(k)) r.fail(g == &grid ? "sweep" : "zip", k + ": is in params too (give it in one place)");
  std::vector<nlohmann::json> combos;
  try {
    combos = sweepCombinations(grid, zip);
  } catch (const std::invalid_argument& e) {
    r.fail(r.has("sweep") ? "sweep" : "zip", e.what());
  }
  std::vector<PipelineSpec> out;
  for (const nlohmann::json& c : combos) {
    PipelineSpec q = p;
    q.name = sweepName(p.name, c);
    q.sweep_base = p.name;
    q.sweep = c;
    for (const auto& [k, v] : c.items()) q.params[k] = v;
    q.checked = checkPipeline(q.type, Params(q.params, r.keyPath("params") + " of " + q.name, lines, r.line("params")));
    out.push_back(std::move(q));
  }
  return out;
}

ExecutorSpec parseExecutor(const YamlReader& r) {
  std::vector<std::string> keys = ExecutorSpec::table().keys();
  keys.push_back("slurm");
  r.allowKeys(keys);
  ExecutorSpec e;
  nlohmann::json top = r.toJson();
  top.erase("slurm");
  Params p(top, r.path(), r.keyLines(), r.line(""));
  ExecutorSpec::table().read(p, e);
  if (e.type != "local" && e.type != "slurm") p.fail("type", "unknown executor '" + e.type + "' (local, slurm)");
  if (e.jobs > maxThreads())
    p.fail("jobs", "must be between 1 and " + std::to_string(maxThreads()) + " (4x this machine's cores), not " + std::to_string(e.jobs));
  if (r.has("slurm")) {
    const YamlReader s = r.child("slurm");
    if (!s.isMap()) r.fail("slurm", "must be a mapping (partition, time, cpus_per_task, mem, ...)");
    s.allowKeys(SlurmOptions::table().keys());
    Params q = s.params();
    SlurmOptions::table().read(q, e.slurm);
    try {
      e.slurm.validate();
    } catch (const std::invalid_argument& x) {
      q.failCheck(x);
    }
  }
  return e;
}

EvalOptions parseEvaluation(const YamlReader& r) {
  if (!r.isMap() && !r.toJson().is_null()) r.fail("", "must be a mapping of key: value");
  Params p = r.params();
  return readEvalOptions(p);
}

}  // namespace

const OptionTable<ExecutorSpec>& ExecutorSpec::table() {
  using O = ExecutorSpec;
  static const OptionTable<O> t =
      OptionTable<O>()
          .text("type", &O::type, "local or slurm: where the runs go, this machine or a SLURM cluster (one array job; docs/slurm.md)")
          .integer("jobs", &O::jobs, 1, 4096, "local: runs at once, each with its own threads (at most 4x the cores)");
  return t;
}

std::string RunConfig::runDir() const { return (fs::path(output) / name).string(); }

RunConfig parseConfig(const std::string& text, const std::string& file) {
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw fileError(file, e.mark.line + 1, "YAML syntax error: " + clip(e.msg));
  }
  checkYamlDocument(root, file);
  const YamlReader r(root, file, "");
  if (!root.IsMap()) throw fileError(file, 0, "the config must be a YAML mapping (name, datasets, pipelines, ...)");
  r.allowKeys({"name", "output", "repeats", "seed", "timeout", "threads", "datasets", "pipelines", "evaluation", "executor"});
  RunConfig c;
  c.file = file;
  c.text = text;
  c.name = r.text("name", fs::path(file).stem().string());
  if (!isSafeName(c.name)) r.fail("name", "may hold only letters, digits and _ . + -");
  c.output = r.text("output", "results");
  if (trim(c.output).empty()) r.fail("output", "must name a folder (results go to OUTPUT/NAME)");
  c.repeats = static_cast<int>(r.integer("repeats", 1, 1, 10000));
  // Each repeat's seed is seed + repeat, which must stay a seed too.
  c.seed = static_cast<unsigned>(r.integer("seed", 1, 0, kMaxSeed - (c.repeats - 1)));
  c.timeout = r.number("timeout", 3600);
  if (!(c.timeout > 0) || c.timeout > kMaxTimeout)
    r.fail("timeout", "must be positive seconds, at most " + std::to_string(static_cast<long>(kMaxTimeout)));
  c.threads = static_cast<int>(r.integer("threads", 0, 0, maxThreads()));
  if (!r.has("datasets") || !r.child("datasets").isSequence() || r.child("datasets").size() == 0) r.fail("datasets", "must be a non-empty list");
  if (!r.has("pipelines") || !r.child("pipelines").isSequence() || r.child("pipelines").size() == 0) r.fail("pipelines", "must be a non-empty list");
  std::set<std::string> names;
  const YamlReader ds = r.child("datasets");
  for (std::size_t i = 0; i < ds.size(); ++i)
    for (DatasetSpec& d : parseDatasets(ds.item(i), c)) {
      if (!names.insert(d.name).second) ds.item(i).fail("name", "dataset '" + d.name + "' is listed twice");
      c.datasets.push_back(std::move(d));
    }
  // Results, the dataset cache and a user's data never nest in each other, in any order: a
  // delete of one (bench data rm, a user's rm -r of a results folder) must not take the others.
  const std::string cache = DataStore::fromEnvironment().root;
  refuseInside(c.runDir(), cache,
               r.where("output") + ": output: the results would be written into the dataset cache (" + cache +
                   ", BENCH_DATA_DIR), which bench data rm deletes from");
  refuseInside(cache, c.runDir(), r.where("output") + ": output: the dataset cache (" + cache + ", BENCH_DATA_DIR) lies inside the results folder");
  for (const DatasetSpec& d : c.datasets)
    if (d.type != "synthetic") {
      refuseInside(c.runDir(), d.path, r.where("output") + ": output: the results would be written into dataset '" + d.name + "'");
      refuseInside(d.path, c.runDir(), r.where("output") + ": output: dataset '" + d.name + "' lies inside the results folder");
    }
  names.clear();
  const YamlReader ps = r.child("pipelines");
  std::vector<std::size_t> entry;  // [pipeline] its entry in the config (a sweep's combinations share one)
  for (std::size_t i = 0; i < ps.size(); ++i)
    for (PipelineSpec& p : parsePipeline(ps.item(i))) {
      if (!names.insert(p.name).second) ps.item(i).fail("name", "pipeline '" + p.name + "' is listed twice");
      c.pipelines.push_back(std::move(p));
      entry.push_back(i);
    }
  for (std::size_t i = 0; i < c.pipelines.size(); ++i) {
    std::vector<std::string> only;  // a perturbed dataset's entry name stands for all its copies
    for (const std::string& d : c.pipelines[i].only) {
      bool found = false;
      for (const DatasetSpec& x : c.datasets)
        if (x.name == d || x.perturb_base == d) {
          found = true;
          if (std::find(only.begin(), only.end(), x.name) == only.end()) only.push_back(x.name);
        }
      if (!found) ps.item(entry[i]).fail("only", "'" + d + "' is not one of the datasets");
    }
    c.pipelines[i].only = only;
  }
  if (r.has("evaluation")) c.eval = parseEvaluation(r.child("evaluation"));
  if (r.has("executor")) {
    if (!r.child("executor").isMap()) r.fail("executor", "must be a mapping (type, jobs, slurm)");
    c.executor = parseExecutor(r.child("executor"));
  }
  return c;
}

bool PipelineSpec::runsOn(const std::string& dataset) const { return only.empty() || std::find(only.begin(), only.end(), dataset) != only.end(); }

nlohmann::json PipelineSpec::toJson() const {
  nlohmann::json j = {{"name", name}, {"type", type}, {"params", params}, {"threads", threads}, {"timeout", timeout}, {"only", only}};
  if (!sweep_base.empty()) j["sweep"] = {{"base", sweep_base}, {"params", sweep}};  // only then: other identities stay
  return j;
}

PipelineSpec PipelineSpec::fromJson(const nlohmann::json& j) {
  PipelineSpec p;
  p.name = j.at("name");
  p.type = j.at("type");
  p.params = j.at("params");
  p.threads = j.at("threads");
  p.timeout = j.at("timeout");
  p.only = j.value("only", std::vector<std::string>{});
  if (j.contains("sweep")) {
    p.sweep_base = j["sweep"].at("base");
    p.sweep = j["sweep"].at("params");
  }
  return p;
}

}  // namespace bench
