#pragma once
// How big a matrix is and how long it will take, from what the same runs took before: for
// `bench run --dry-run`, so that a sweep of hundreds of cells is never a surprise.
#include <string>
#include <vector>

#include "src/runner/plan.h"

namespace bench {

struct MatrixEstimate {
  std::size_t datasets = 0, pipelines = 0, cells = 0, runs = 0, todo = 0;
  std::size_t known = 0;    // runs to do whose cell ran before with the same dataset and pipeline settings
  std::size_t guessed = 0;  // runs to do estimated by their pipeline's mean on other datasets
  double run_seconds = 0;   // the estimated run times, summed (known and guessed)
  double wall_seconds = 0;  // the same runs spread over `parallel` slots (longest first)
  int parallel = 1;
};

// `parallel`: how many runs go at once (local: --jobs; SLURM: max_parallel, 0 = all).
// Previous times are the `timing.wall_s` of metrics.json in the cells' own folders, any repeat,
// counted only when the run's identity has the same dataset and pipeline hashes.
MatrixEstimate estimateMatrix(const std::vector<PlannedRun>& all, const std::vector<PlannedRun>& todo, int parallel);
// "# matrix: 2 datasets x 3 pipelines = 6 cells, 2 repeats: 12 runs, 12 to run\n# estimated: ..."
std::string estimateText(const MatrixEstimate& e, int repeats);

}  // namespace bench
