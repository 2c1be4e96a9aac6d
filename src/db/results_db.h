#pragma once
// The results database (SQLite; default RESULTS/bench.db beside the results folders): every run
// a results folder holds, recorded once, with its identity, status and reason, timing, spec and
// every figure of its metrics.json, so that a cell's history over nights and commits can be read
// back. The run folders stay the record: the database is filled from them (after `bench run`,
// `bench collect`, or `bench db import`), one transaction per run, and can always be made again
// from them. On a cluster only the submitting side opens it (SQLite's locks are not safe on
// network file systems); SLURM tasks never do.
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "src/db/sqlite.h"

namespace bench {

// RESULTS_ROOT/bench.db: the database of the results folders under one output root.
std::string defaultDatabasePath(const std::string& output_root);

struct ImportResult {
  int added = 0;                     // runs recorded now
  int already = 0;                   // runs the database had (same folder, same metrics.json)
  int reused = 0;                    // recorded runs put back by `reuse: true` (recorded as the run they are)
  std::vector<std::string> skipped;  // "runs/D/P/rep-K: why" (an unreadable metrics.json)
};

// One recorded run, as the history and the gate read it back.
struct StoredRun {
  long long id = 0, session = 0;
  std::string started_utc, name, results_folder, run_dir, dataset, pipeline, dataset_type, pipeline_type;
  int repeat = 0;
  long long seed = 0;
  std::string identity, cell_identity, revision, machine, status, reason, diverged, partial, finished_utc;
  nlohmann::json spec, versions;          // spec.json and versions.json as recorded
  std::map<std::string, double> figures;  // by the summary's keys (metric_defs): ate_rmse, wall_time, ...
  bool ok() const { return status == "ok"; }
};

class ResultsDb {
 public:
  // For writing: made when missing, brought to the current schema; for reading: as it is (an
  // older schema is an error that says how to update it).
  static std::unique_ptr<ResultsDb> openForWriting(const std::string& path);
  static std::unique_ptr<ResultsDb> openForReading(const std::string& path);

  // Records every run of a results folder (OUTPUT/NAME) the database does not hold yet.
  ImportResult importFolder(const std::string& results_folder);

  // The runs of a cell (both empty: of every cell), oldest session first, then by repeat.
  std::vector<StoredRun> runs(const std::string& dataset = "", const std::string& pipeline = "") const;

  SqliteDb& sql() { return db_; }
  const SqliteDb& sql() const { return db_; }

 private:
  ResultsDb(const std::string& path, SqliteDb::Mode mode);
  void refreshMetricKeys();
  SqliteDb db_;
};

}  // namespace bench
