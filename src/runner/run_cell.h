#pragma once
// One cell of the matrix: (dataset, pipeline, repeat). The parent side runs it as a child
// process and records the outcome; the child side (`bench-full _cell SPEC`, cell_main.h) runs
// the pipeline.
#include <atomic>
#include <functional>
#include <nlohmann/json.hpp>
#include <string>

#include "datasets/dataset.h"
#include "datasets/dataset_spec.h"
#include "src/config/config.h"
#include "src/runner/cell_spec.h"

namespace bench {

struct CellOutcome {
  bool ok = false;
  bool fatal = false;  // the run could not be recorded (e.g. disk full): start no more runs
  std::string error;
  nlohmann::json metrics;
};

// The parent side: runs the cell in `final_dir` (built in final_dir.partial, renamed when
// complete; the partial folder's name is unique to this attempt, so an orphan of a killed
// earlier attempt cannot write into it). `exe` is the bench binary. Returns the outcome; metrics.json holds it too. When
// interrupted, the partial folder is removed and nothing is recorded. `preloaded`: the cell's
// dataset as the matrix runner read it (else it is read here, for the evaluation and the cloud).
CellOutcome runCell(const CellSpec& spec, const std::string& final_dir, const std::string& exe, const std::string& config_text,
                    const nlohmann::json& versions, const std::atomic<bool>* interrupt, const std::function<void(std::size_t, std::size_t)>& progress,
                    const Dataset* preloaded = nullptr);

// Records a run that could not run to its end (e.g. SLURM killed its task): a run folder with a
// failed metrics.json naming the error, the log's tail and `extra` fields. Replaces the folder.
void writeFailedRun(const CellSpec& spec, const std::string& final_dir, const std::string& error, const std::string& log_tail,
                    const nlohmann::json& extra);

// Keeps in the run folder what its evaluation needs from the dataset: groundtruth.txt (the
// ground truth as loaded, TUM) and eval_input.json (the frames' stamps, the
// ground truth's hash). A run is then evaluated — at the end of the run and by `bench eval --run`
// later — against the ground truth it was made with, whatever happens to the dataset.
void keepEvalInputs(const std::string& dir, const Dataset& data);

// Evaluates a run folder's trajectory against the ground truth kept in it (keepEvalInputs).
// Returns the "eval" block of metrics.json (null when the dataset had no ground truth) and, when
// asked, the alignment it found. The matched and aligned pair (and georeferenced exports) are
// written into `out_dir` unless it is empty. Throws on failure. Reads `dir`, never writes it.
nlohmann::json evaluateRun(const std::string& dir, const DatasetSpec& spec, const EvalOptions& eval, const std::string& out_dir,
                           Sim3* alignment = nullptr);

// C2M of a finished run's cloud.ply against the dataset's reference mesh, after the cloud is
// brought into the ground-truth frame with the trajectory's alignment. Writes cloud_c2m.ply
// (distances as a scalar field) and cloud_c2m_colored.ply; returns the "c2m" block, or null when
// the run has no cloud or the dataset no mesh.
nlohmann::json measureCloud(const std::string& dir, const Dataset& data, const Sim3& alignment, int threads);

}  // namespace bench
