#pragma once
// The benchmark config (YAML): run name and output root, datasets, pipelines, evaluation
// options, repeats, timeouts. Every key is checked: unknown keys, wrong types and missing paths
// are errors naming the key and the line.
#include <functional>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "datasets/dataset_spec.h"
#include "pipelines/pipeline_config.h"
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
  // Its params as the type's table read them (requirements, tool versions): made once, when the
  // config is read; not in the JSON (a spec read back from JSON has none).
  std::shared_ptr<const PipelineConfig> checked;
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

// Parses and validates; each pipeline's parameters are checked once by its type's table
// (pipelines/pipeline_types.h), the result kept in its PipelineSpec::checked.
RunConfig loadConfig(const std::string& path);  // src/config/config_load.cc
RunConfig parseConfig(const std::string& yaml_text, const std::string& file_name);

}  // namespace bench
