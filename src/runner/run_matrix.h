#pragma once
// The benchmark matrix: every pipeline on every dataset, every repeat, each as an isolated run,
// executed locally or on SLURM (src/runner/executor.h), then the summary tables.
#include <string>

#include "src/config/config.h"
#include "src/runner/run_options.h"

namespace bench {

// Runs the matrix, then writes the summary tables. Ctrl-C (SIGINT) or SIGTERM stops the current
// run, keeps every finished one and still writes the tables.
MatrixResult runMatrix(const RunConfig& cfg, const RunOptions& opt, const TableWriter& write_tables);

// `bench collect RUN_DIR`: asks SLURM about every submission of a run folder, records tasks it
// killed as failed runs, and writes the manifest and summary once no task is active.
MatrixResult collectRun(const std::string& run_dir, bool progress, const TableWriter& write_tables);

}  // namespace bench
