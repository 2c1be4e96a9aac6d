#pragma once
// Reuse by identity (#43, docs/history.md "Reuse"): a reference pipeline whose program, options
// and data have not changed need not draw new noise every night. For a planned run of a pipeline
// with `reuse: true`, the latest recorded run of the same identity (dataset, data, pipeline
// params, evaluation, seed; the harness revision may differ) whose recorded tool versions equal
// the current ones is put back in its folder: its metrics.json (with the planned run's identity,
// so --resume keeps it, and a "reused" block naming where it came from), spec.json and
// versions.json as recorded, and the other files of its run folder when that folder still
// exists. A failed run is reused as failed: what a configuration gave is not chosen.
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "src/db/results_db.h"

namespace bench {

struct ReusedRun {
  std::string from;    // "runs/D/P/rep-K of RESULTS/NAME (2026-12-20T02:00:00Z, revision abc1234)"
  bool files = false;  // the original folder's other files were copied (else the figures only)
};

// Writes the run folder `dir` (which must not exist) from the database, or returns nothing when
// no recorded run matches. `identity`: the planned run's; `versions`: the tool versions the run
// would record now (every recorded key but git_revision must have the same value there).
// Only a run of the same cell (dataset and pipeline names) is taken: two entries with the same
// params have one identity but are two cells.
std::optional<ReusedRun> reuseRecordedRun(const ResultsDb& db, const std::string& dataset, const std::string& pipeline,
                                          const nlohmann::json& identity, const nlohmann::json& versions, const std::string& dir);

}  // namespace bench
