#pragma once
// The results database's schema, versioned (SQLite's user_version): each version is a list of
// statements that take the database from the one before, applied in one transaction when a
// bench opens an older database; a database of a newer bench is refused, never rewritten. The
// tables (docs/history.md has them with every column):
//   sessions  one `bench run` (or `bench collect`) of one results folder: its manifest
//   runs      one run folder as it finished: identity, status and reason, timing, spec, metrics.json
//   figures   every number of a run's metrics.json by its JSON pointer (arrays stay in metrics)
//   metric_keys  the summary's figures (key, pointer, unit, direction, gate), for queries by key
#include <string>
#include <vector>

namespace bench {

class SqliteDb;

// The statements of each schema version, in order: [0] makes version 1 from nothing.
const std::vector<std::vector<std::string>>& schemaMigrations();
inline int currentSchemaVersion() { return static_cast<int>(schemaMigrations().size()); }

// Brings a read-write database to the current version (an empty one is made from nothing); a
// SQLite file of something else (tables of its own, no version) or of a newer schema is an
// error naming it. Returns the version it found.
int migrateSchema(SqliteDb& db);
// The version of a database (0: none yet); checks that a read-only one can be read by this bench.
int schemaVersion(const SqliteDb& db);
// A database this bench may write to: of a schema it knows, not another program's (no change made).
void requireWritableSchema(SqliteDb& db);
void requireReadableSchema(const SqliteDb& db);

}  // namespace bench
