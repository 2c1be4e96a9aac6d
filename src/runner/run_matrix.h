#pragma once
// The benchmark matrix: every pipeline on every dataset, every repeat, each as an isolated run.
#include <string>

#include "src/config/config.h"

namespace bench {

struct RunOptions {
  bool resume = false;  // skip runs that already succeeded; rerun failed and missing ones
  std::string exe;      // the bench binary (runs are `exe _cell SPEC`)
  bool progress = true;
  int jobs = 1;         // runs at once (local executor); each run's declared threads are respected
};

struct MatrixResult {
  int total = 0, ran = 0, skipped = 0, failed = 0;
  bool interrupted = false;
};

// Folder of one run: OUTPUT/NAME/runs/DATASET/PIPELINE/rep-K.
std::string cellDir(const RunConfig& c, const std::string& dataset, const std::string& pipeline, int repeat);

// Runs the matrix, then writes the summary tables. Ctrl-C (SIGINT) or SIGTERM stops the current
// run, keeps every finished one and still writes the tables.
MatrixResult runMatrix(const RunConfig& cfg, const RunOptions& opt);

}  // namespace bench
