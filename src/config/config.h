#pragma once
// The benchmark config (YAML): run name and output root, datasets, pipelines, evaluation
// options, repeats, timeouts. Every key is checked: unknown keys, wrong types and missing paths
// are errors naming the key and the line.
#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "datasets/dataset_spec.h"
#include "src/core/evaluate.h"
#include "src/io/eval_options.h"
#include "src/config/slurm_options.h"
#include "src/util/params.h"

namespace bench {

struct PipelineSpec {
  std::string name, type;
  nlohmann::json params = nlohmann::json::object();
  int threads = 0;                // 0: the run's default
  double timeout = 0;             // seconds; 0: the run's default
  std::vector<std::string> only;  // datasets this pipeline runs on; empty: all
  // Reuse a recorded run of the same identity (dataset, data, params, evaluation, seed) and tool
  // versions from the results database instead of running it again (a reference pipeline whose
  // program did not change: docs/history.md, "Reuse"). Not part of the identity.
  bool reuse = false;
  // One combination of a sweep (src/config/sweep.h): the entry's name and its swept parameters.
  std::string sweep_base;
  nlohmann::json sweep = nlohmann::json::object();
  bool runsOn(const std::string& dataset) const;
  nlohmann::json toJson() const;
  static PipelineSpec fromJson(const nlohmann::json& j);
};

// Where the runs execute (`executor:`; `bench run --executor/--jobs` override it).
struct ExecutorSpec {
  std::string type = "local";  // local | slurm
  int jobs = 1;                // local: runs at once
  SlurmOptions slurm;
  static const OptionTable<ExecutorSpec>& table();  // `executor:` (its `slurm:` block: SlurmOptions::table)
};

struct RunConfig {
  std::string file;  // the config's path
  std::string text;  // the config as written (copied into every run folder)
  std::string name;
  std::string output = "results";
  int repeats = 1;
  unsigned seed = 1;
  double timeout = 3600;  // seconds per run
  int threads = 0;        // 0: all cores
  std::vector<DatasetSpec> datasets;
  std::vector<PipelineSpec> pipelines;
  EvalOptions eval;
  ExecutorSpec executor;

  std::string runDir() const;  // output/name
};

// Parses and validates; pipeline parameters are validated by creating each pipeline once
// (src/config/config_load.cc).
RunConfig loadConfig(const std::string& path);
RunConfig parseConfig(const std::string& yaml_text, const std::string& file_name);
// The same with another check of each pipeline's parameters (the config fuzz target checks
// them without building pipelines).
using ParamsCheck = std::function<void(const std::string& type, Params params)>;
RunConfig parseConfigWith(const std::string& yaml_text, const std::string& file_name, const ParamsCheck& check);

}  // namespace bench
