#include "src/db/sqlite.h"

#include <sqlite3.h>

#include <chrono>
#include <filesystem>
#include <thread>

#include "src/util/error.h"

namespace bench {

SqliteDb::SqliteDb(const std::string& path, Mode mode, int busy_timeout_ms) : path_(path), mode_(mode), busy_timeout_ms_(busy_timeout_ms) {
  if (mode == Mode::ReadOnly && !std::filesystem::exists(path))
    throw fileError(path, 0, "no such results database (bench run or bench db import makes one)");
  if (std::filesystem::is_directory(path)) throw fileError(path, 0, "is a folder, not a results database");
  const int flags = mode == Mode::ReadOnly ? SQLITE_OPEN_READONLY : (SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE);
  const int rc = sqlite3_open_v2(path.c_str(), &db_, flags | SQLITE_OPEN_NOMUTEX, nullptr);
  if (rc != SQLITE_OK) {
    const std::string msg = db_ ? sqlite3_errmsg(db_) : sqlite3_errstr(rc);
    sqlite3_close(db_);
    db_ = nullptr;
    throw fileError(path, 0, "cannot open the results database: " + msg);
  }
  sqlite3_extended_result_codes(db_, 1);
  sqlite3_busy_timeout(db_, busy_timeout_ms);
  try {
    // The first read of the file: a file that is not a database says so here, before anything
    // could be written to it.
    exec("SELECT count(*) FROM sqlite_master");
    exec("PRAGMA foreign_keys=ON");
  } catch (...) {
    sqlite3_close(db_);
    db_ = nullptr;
    throw;
  }
}

SqliteDb::~SqliteDb() {
  if (db_) sqlite3_close_v2(db_);
}

void SqliteDb::fail(int rc, const std::string& what) const {
  const int primary = rc & 0xff;
  const std::string msg = db_ ? sqlite3_errmsg(db_) : sqlite3_errstr(rc);
  if (primary == SQLITE_NOTADB || primary == SQLITE_CORRUPT)
    throw Error(path_ + ": not a usable SQLite database (" + msg + "); it is left as it is: move it away or name another with --db");
  if (primary == SQLITE_FULL || primary == SQLITE_IOERR) throw DiskError(path_ + ": " + what + ": " + msg);
  throw Error(path_ + ": " + what + ": " + msg);
}

void SqliteDb::exec(const std::string& sql) {
  char* err = nullptr;
  const int rc = sqlite3_exec(db_, sql.c_str(), nullptr, nullptr, &err);
  if (rc != SQLITE_OK) {
    if (err) sqlite3_free(err);
    fail(rc, sql.substr(0, sql.find_first_of("(\n")));
  }
}

void SqliteDb::useWriteAheadLog() {
  // Switching needs the file to itself, and SQLite answers "busy" at once (without its busy
  // handler) while another connection holds it, as when two benches open a new database
  // together: so it is retried, here, until the busy timeout; once one has switched, the
  // others find it switched.
  const auto until = std::chrono::steady_clock::now() + std::chrono::milliseconds(busy_timeout_ms_);
  for (;;) {
    sqlite3_stmt* st = nullptr;
    int rc = sqlite3_prepare_v2(db_, "PRAGMA journal_mode=WAL", -1, &st, nullptr);
    if (rc == SQLITE_OK) {
      rc = sqlite3_step(st);
      if (rc == SQLITE_ROW) rc = SQLITE_OK;
    }
    sqlite3_finalize(st);
    if (rc == SQLITE_OK) break;
    if ((rc & 0xff) != SQLITE_BUSY && (rc & 0xff) != SQLITE_LOCKED) fail(rc, "PRAGMA journal_mode=WAL");
    if (std::chrono::steady_clock::now() > until) fail(rc, "PRAGMA journal_mode=WAL (another bench held the database for the whole busy timeout)");
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  // In WAL mode NORMAL loses no committed transaction when the process dies (at worst the last
  // ones at a power cut) and never corrupts the file.
  exec("PRAGMA synchronous=NORMAL");
}

long long SqliteDb::lastInsertId() const { return sqlite3_last_insert_rowid(db_); }

Statement::Statement(const SqliteDb& db, const std::string& sql) : db_(db), sql_(sql) {
  const int rc = sqlite3_prepare_v2(db.handle(), sql.c_str(), static_cast<int>(sql.size()), &st_, nullptr);
  if (rc != SQLITE_OK) db_.fail(rc, "the query '" + sql.substr(0, 200) + "'");
  if (!st_) throw Error(db.path() + ": the query is empty");
}

Statement::~Statement() { sqlite3_finalize(st_); }

Statement& Statement::bind(int i, const std::string& v) {
  const int rc = sqlite3_bind_text(st_, i, v.data(), static_cast<int>(v.size()), SQLITE_TRANSIENT);
  if (rc != SQLITE_OK) db_.fail(rc, "binding parameter " + std::to_string(i));
  return *this;
}
Statement& Statement::bind(int i, double v) {
  const int rc = sqlite3_bind_double(st_, i, v);
  if (rc != SQLITE_OK) db_.fail(rc, "binding parameter " + std::to_string(i));
  return *this;
}
Statement& Statement::bind(int i, long long v) {
  const int rc = sqlite3_bind_int64(st_, i, v);
  if (rc != SQLITE_OK) db_.fail(rc, "binding parameter " + std::to_string(i));
  return *this;
}
Statement& Statement::bindNull(int i) {
  const int rc = sqlite3_bind_null(st_, i);
  if (rc != SQLITE_OK) db_.fail(rc, "binding parameter " + std::to_string(i));
  return *this;
}

bool Statement::step() {
  const int rc = sqlite3_step(st_);
  if (rc == SQLITE_ROW) return true;
  if (rc == SQLITE_DONE) return false;
  db_.fail(rc, "the query '" + sql_.substr(0, 200) + "'");
}

void Statement::reset() {
  sqlite3_reset(st_);
  sqlite3_clear_bindings(st_);
}

int Statement::columns() const { return sqlite3_column_count(st_); }
std::string Statement::name(int c) const { return sqlite3_column_name(st_, c); }
bool Statement::isNull(int c) const { return sqlite3_column_type(st_, c) == SQLITE_NULL; }
bool Statement::isNumber(int c) const {
  const int t = sqlite3_column_type(st_, c);
  return t == SQLITE_INTEGER || t == SQLITE_FLOAT;
}
double Statement::real(int c) const { return sqlite3_column_double(st_, c); }
long long Statement::integer(int c) const { return sqlite3_column_int64(st_, c); }
std::string Statement::text(int c) const {
  const unsigned char* t = sqlite3_column_text(st_, c);
  return t ? std::string(reinterpret_cast<const char*>(t), static_cast<std::size_t>(sqlite3_column_bytes(st_, c))) : std::string();
}

Transaction::Transaction(SqliteDb& db) : db_(db) { db_.exec("BEGIN IMMEDIATE"); }
Transaction::~Transaction() {
  if (done_) return;
  try {
    db_.exec("ROLLBACK");
  } catch (...) {
  }
}
void Transaction::commit() {
  db_.exec("COMMIT");
  done_ = true;
}

}  // namespace bench
