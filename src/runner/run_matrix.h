#pragma once
// The benchmark matrix: every pipeline on every dataset, every repeat, each as an isolated run,
// executed locally or on SLURM (src/runner/executor.h), then the summary tables.
#include <functional>
#include <string>

#include "src/config/config.h"

namespace bench {

struct RunOptions {
  bool resume = false;  // skip runs that already succeeded; rerun failed and missing ones
  std::string exe;      // the bench binary (runs are `exe _cell SPEC`)
  bool progress = true;
  bool dry_run = false;   // print what would run (the SLURM job script), write nothing
  ExecutorSpec executor;  // from the config, with the command line's overrides
  bool wait = false;      // wait for another bench that holds the results folder, instead of refusing
  // For a run of a pipeline with `reuse: true` whose folder is not there: puts a recorded run of
  // the same identity back in `dir` and says where it came from, or returns "" (then it runs).
  // The CLI passes the results database's (src/db/reuse.h); none: every run runs.
  std::function<std::string(const std::string& dataset, const std::string& pipeline, const std::string& dir, const nlohmann::json& identity,
                            const nlohmann::json& versions)>
      reuse;
};

struct MatrixResult {
  int total = 0, ran = 0, skipped = 0, failed = 0, reused = 0;
  bool interrupted = false;
  bool aborted = false;      // a run could not be recorded (disk full): no more runs were started
  std::string tables_error;  // why the tables could not be written ("" when they were)
  bool complete = true;      // false: runs are still under way elsewhere (SLURM); `bench collect` later
  std::string message;
  std::string dry_run;  // the dry run's text
};

// Writes the summary tables of a run folder (the report layer's writeSummary). Passed in, so that
// the runner does not depend on the layer that reads what it writes.
using TableWriter = std::function<void(const std::string& run_dir)>;

// Runs the matrix, then writes the summary tables. Ctrl-C (SIGINT) or SIGTERM stops the current
// run, keeps every finished one and still writes the tables.
MatrixResult runMatrix(const RunConfig& cfg, const RunOptions& opt, const TableWriter& write_tables);

// `bench collect RUN_DIR`: asks SLURM about every submission of a run folder, records tasks it
// killed as failed runs, and writes the manifest and summary once no task is active.
MatrixResult collectRun(const std::string& run_dir, bool progress, const TableWriter& write_tables);

}  // namespace bench
