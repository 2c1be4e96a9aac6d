#include "src/db/schema.h"

#include "src/db/sqlite.h"
#include "src/util/error.h"

namespace bench {

const std::vector<std::vector<std::string>>& schemaMigrations() {
  static const std::vector<std::vector<std::string>> m = {
      // 1: sessions, runs and their figures.
      {R"(CREATE TABLE sessions(
           id INTEGER PRIMARY KEY,
           results_folder TEXT NOT NULL,  -- absolute path of OUTPUT/NAME
           name TEXT NOT NULL,            -- the config's name
           started_utc TEXT NOT NULL,     -- when the bench run began (the manifest's), ISO 8601
           revision TEXT NOT NULL,        -- the harness revision (git describe)
           machine TEXT NOT NULL,         -- host, cpu, cores
           config_hash TEXT NOT NULL,
           manifest TEXT NOT NULL,        -- manifest.json as written
           UNIQUE(results_folder, started_utc)))",
       R"(CREATE TABLE runs(
           id INTEGER PRIMARY KEY,
           session_id INTEGER NOT NULL REFERENCES sessions(id),
           results_folder TEXT NOT NULL,
           run_dir TEXT NOT NULL,         -- inside the results folder: runs/DATASET/PIPELINE/rep-K
           dataset TEXT NOT NULL,
           pipeline TEXT NOT NULL,
           dataset_type TEXT NOT NULL,
           pipeline_type TEXT NOT NULL,
           repeat INTEGER NOT NULL,
           seed INTEGER NOT NULL,
           identity TEXT NOT NULL,        -- the run's identity hash (metrics.json)
           id_dataset TEXT NOT NULL, id_data TEXT NOT NULL, id_pipeline TEXT NOT NULL, id_evaluation TEXT NOT NULL,
           revision TEXT NOT NULL,
           cell_identity TEXT NOT NULL,   -- dataset, data, pipeline and evaluation: what a cell's history must share
           status TEXT NOT NULL,          -- ok | failed
           reason TEXT NOT NULL,          -- why it failed ('' when ok)
           diverged TEXT NOT NULL,        -- why it is marked diverged ('' when not)
           partial TEXT NOT NULL,         -- why it is marked partial ('' when not)
           wall_s REAL, cpu_s REAL, peak_rss_mb REAL,
           finished_utc TEXT NOT NULL,
           content_hash TEXT NOT NULL,    -- of metrics.json: a run is recorded once
           metrics TEXT NOT NULL,         -- metrics.json as written
           spec TEXT NOT NULL,            -- spec.json ('{}' when the folder has none)
           versions TEXT NOT NULL,        -- versions.json ('{}' when none)
           recorded_utc TEXT NOT NULL,
           UNIQUE(results_folder, run_dir, content_hash)))",
       R"(CREATE TABLE figures(
           run_id INTEGER NOT NULL REFERENCES runs(id) ON DELETE CASCADE,
           pointer TEXT NOT NULL,         -- JSON pointer into metrics.json, e.g. /eval/ape/translation_m/rmse
           value REAL NOT NULL,
           PRIMARY KEY(run_id, pointer)) WITHOUT ROWID)"},
      // 2: the summary's figures by key, the indexes the history reads by, and a view of both.
      {R"(CREATE TABLE metric_keys(
           key TEXT PRIMARY KEY, pointer TEXT NOT NULL, title TEXT NOT NULL, unit TEXT NOT NULL,
           higher_is_better INTEGER NOT NULL, gate TEXT NOT NULL))",
       "CREATE INDEX runs_cell ON runs(dataset, pipeline, finished_utc)", "CREATE INDEX runs_session ON runs(session_id)",
       "CREATE INDEX figures_pointer ON figures(pointer)",
       R"(CREATE VIEW cell_figures AS
           SELECT r.id AS run_id, s.started_utc, s.name, r.results_folder, r.run_dir, r.dataset, r.pipeline, r.repeat, r.seed,
                  r.revision, r.status, r.diverged, r.partial, k.key, f.value
           FROM runs r JOIN sessions s ON s.id = r.session_id
                       JOIN figures f ON f.run_id = r.id JOIN metric_keys k ON k.pointer = f.pointer)"},
  };
  return m;
}

int schemaVersion(const SqliteDb& db) {
  Statement st(db, "PRAGMA user_version");
  return st.step() ? static_cast<int>(st.integer(0)) : 0;
}

namespace {
std::string foreignTables(const SqliteDb& db) {
  Statement st(db, "SELECT name FROM sqlite_master WHERE type = 'table' ORDER BY name");
  std::string names;
  while (st.step()) names += (names.empty() ? "" : ", ") + st.text(0);
  return names;
}

void checkVersion(const SqliteDb& db, int version) {
  if (version > currentSchemaVersion())
    throw Error(db.path() + ": a results database of schema " + std::to_string(version) + ", made by a newer bench (this one knows up to " +
                std::to_string(currentSchemaVersion()) + "); it is left as it is");
  if (version == 0) {
    const std::string tables = foreignTables(db);
    if (!tables.empty())
      throw Error(db.path() + ": a SQLite database, but not a bench results database (its tables: " + tables + "); it is left as it is");
  }
}
}  // namespace

void requireWritableSchema(SqliteDb& db) {
  // The version and the tables read in one snapshot: another bench may be making the schema
  // at this moment, and its tables without its version would look like another program's.
  db.exec("BEGIN");
  try {
    checkVersion(db, schemaVersion(db));
  } catch (...) {
    db.exec("ROLLBACK");
    throw;
  }
  db.exec("COMMIT");
}

void requireReadableSchema(const SqliteDb& db) {
  const int v = schemaVersion(db);
  checkVersion(db, v);
  if (v < currentSchemaVersion())
    throw Error(db.path() + ": a results database of schema " + std::to_string(v) + " (this bench reads " + std::to_string(currentSchemaVersion()) +
                "): `bench db import` on it, or any bench run recording into it, brings it up to date");
}

int migrateSchema(SqliteDb& db) {
  Transaction t(db);  // the write lock first: two benches opening an old database migrate it once
  const int found = schemaVersion(db);
  checkVersion(db, found);
  const auto& m = schemaMigrations();
  for (int v = found; v < currentSchemaVersion(); ++v)
    for (const std::string& sql : m[static_cast<std::size_t>(v)]) db.exec(sql);
  if (found < currentSchemaVersion()) db.exec("PRAGMA user_version = " + std::to_string(currentSchemaVersion()));
  t.commit();
  return found;
}

}  // namespace bench
