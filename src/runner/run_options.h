#pragma once
// How a matrix is run (`bench run`'s options) and what came of it.
#include <functional>
#include <nlohmann/json.hpp>
#include <string>

#include "src/config/config.h"

namespace bench {

struct RunOptions {
  bool resume = false;  // skip runs that already succeeded; rerun failed and missing ones
  std::string exe;      // the bench-full binary (runs are `exe _cell SPEC`)
  bool progress = true;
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
};

// Writes the summary tables of a run folder (the report layer's writeSummary). Passed in, so that
// the runner does not depend on the layer that reads what it writes.
using TableWriter = std::function<void(const std::string& run_dir)>;

}  // namespace bench
