#pragma once
// The benchmark matrix as a list of runs: every pipeline on every dataset it runs on, every
// repeat, in config order (repeat, dataset, pipeline), each with its own folder and seed.
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "pipelines/pipeline_config.h"
#include "src/config/config.h"
#include "src/results/run_folder.h"
#include "src/runner/run_cell.h"

namespace bench {

struct PlannedRun {
  CellSpec spec;
  std::string dir;  // OUTPUT/NAME/runs/DATASET/PIPELINE/rep-K
  int index = 0;    // 1-based position in the matrix
};

// Folder of one run: OUTPUT/NAME/runs/DATASET/PIPELINE/rep-K.
std::string cellDir(const RunConfig& c, const std::string& dataset, const std::string& pipeline, int repeat);

// `default_threads`: the thread count of a run whose pipeline and config declare none;
// `fingerprints`: datasetFingerprint of each dataset by name (part of each run's identity).
std::vector<PlannedRun> planRuns(const RunConfig& cfg, int default_threads, const std::map<std::string, std::string>& fingerprints = {});

// Each pipeline of the config as checked when the config was read (its requirements and tools;
// checked here for a spec that was not, e.g. one read back from JSON), by pipeline name.
using MatrixPipelines = std::map<std::string, std::shared_ptr<const PipelineConfig>>;
MatrixPipelines matrixPipelines(const RunConfig& cfg);

// Versions of the harness and of the tools the matrix uses (COLMAP when a pipeline is COLMAP).
nlohmann::json matrixVersions(const RunConfig& cfg, const MatrixPipelines& made);

// manifest.json: config hash, seeds, versions, packages, machine, order of datasets/pipelines,
// and the planned runs with their folder and identity ("runs": what the tables are made of).
nlohmann::json matrixManifest(const RunConfig& cfg, const nlohmann::json& versions, const std::vector<PlannedRun>& runs);

}  // namespace bench
