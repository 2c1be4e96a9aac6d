#pragma once
// One cell of the matrix: (dataset, pipeline, repeat). The parent side runs it as a child
// process and records the outcome; the child side (`bench _cell SPEC`) runs the pipeline.
#include <atomic>
#include <functional>
#include <nlohmann/json.hpp>
#include <string>

#include "datasets/dataset.h"
#include "datasets/dataset_spec.h"
#include "src/config/config.h"

namespace bench {

struct CellSpec {
  DatasetSpec dataset;
  PipelineSpec pipeline;
  int repeat = 0;
  unsigned seed = 1;
  int threads = 1;
  double timeout = 3600;
  EvalOptions eval;
  nlohmann::json toJson() const;
  static CellSpec fromJson(const nlohmann::json& j);
  std::string label() const;  // "dataset / pipeline #repeat"
};

// The child side: loads the dataset, runs the pipeline, writes trajectory.txt, cloud.ply and
// pipeline.json into `dir`. Returns the process exit code.
int cellMain(const std::string& spec_path);

struct CellOutcome {
  bool ok = false;
  std::string error;
  nlohmann::json metrics;
};

// The parent side: runs the cell in `final_dir` (built in final_dir.partial, renamed when
// complete). `exe` is the bench binary. Returns the outcome; metrics.json holds it too. When
// interrupted, the partial folder is removed and nothing is recorded.
CellOutcome runCell(const CellSpec& spec, const std::string& final_dir, const std::string& exe, const std::string& config_text,
                    const nlohmann::json& versions, const std::atomic<bool>* interrupt,
                    const std::function<void(std::size_t, std::size_t)>& progress);

// Records a run that could not run to its end (e.g. SLURM killed its task): a run folder with a
// failed metrics.json naming the error, the log's tail and `extra` fields. Replaces the folder.
void writeFailedRun(const CellSpec& spec, const std::string& final_dir, const std::string& error, const std::string& log_tail,
                    const nlohmann::json& extra);

// Evaluates a finished run folder's trajectory against the dataset `data` (loaded from `spec`;
// used by runCell, public for re-evaluation). Returns the "eval" block of metrics.json (null when
// the dataset has no ground truth) and, when asked, the alignment it found; throws on failure.
nlohmann::json evaluateRun(const std::string& dir, const DatasetSpec& spec, const Dataset& data, const EvalOptions& eval,
                           Sim3* alignment = nullptr);

// C2M of a finished run's cloud.ply against the dataset's reference mesh, after the cloud is
// brought into the ground-truth frame with the trajectory's alignment. Writes cloud_c2m.ply
// (distances as a scalar field) and cloud_c2m_colored.ply; returns the "c2m" block, or null when
// the run has no cloud or the dataset no mesh.
nlohmann::json measureCloud(const std::string& dir, const Dataset& data, const Sim3& alignment, int threads);

}  // namespace bench
