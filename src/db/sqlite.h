#pragma once
// SQLite, held the way every user of the results database needs it: the file named in every
// error, a busy timeout (two `bench run` on one database wait for each other instead of failing),
// write-ahead logging, prepared statements, and transactions that roll back unless committed (a
// process killed mid-way leaves what it had committed, never half of a run). A file that is not
// a SQLite database is an error naming it, and is never written to.
#include <string>

struct sqlite3;
struct sqlite3_stmt;

namespace bench {

class SqliteDb {
 public:
  enum class Mode { ReadWrite, ReadOnly };
  // ReadWrite creates the file (its folder must exist); ReadOnly needs it.
  SqliteDb(const std::string& path, Mode mode, int busy_timeout_ms = 30000);
  ~SqliteDb();
  SqliteDb(const SqliteDb&) = delete;
  SqliteDb& operator=(const SqliteDb&) = delete;

  void exec(const std::string& sql);  // statements without results
  // Write-ahead logging (readers never wait for a writer) with synchronous=NORMAL; persistent in
  // the file, so only for a file known to be ours.
  void useWriteAheadLog();
  long long lastInsertId() const;
  const std::string& path() const { return path_; }
  bool readOnly() const { return mode_ == Mode::ReadOnly; }
  sqlite3* handle() const { return db_; }
  // An error for SQLite's code `rc` in `what`: "FILE: what: SQLite's message" (a DiskError when
  // the disk is full or failing).
  [[noreturn]] void fail(int rc, const std::string& what) const;

 private:
  std::string path_;
  Mode mode_;
  int busy_timeout_ms_;
  sqlite3* db_ = nullptr;
};

class Statement {
 public:
  Statement(const SqliteDb& db, const std::string& sql);
  ~Statement();
  Statement(const Statement&) = delete;
  Statement& operator=(const Statement&) = delete;

  Statement& bind(int i, const std::string& v);  // 1-based, as SQLite counts
  Statement& bind(int i, double v);
  Statement& bind(int i, long long v);
  Statement& bind(int i, int v) { return bind(i, static_cast<long long>(v)); }
  Statement& bindNull(int i);
  bool step();  // true: a row is there to read; false: done
  void reset();

  int columns() const;
  std::string name(int c) const;
  bool isNull(int c) const;
  bool isNumber(int c) const;  // an integer or a real
  double real(int c) const;
  long long integer(int c) const;
  std::string text(int c) const;

 private:
  const SqliteDb& db_;
  sqlite3_stmt* st_ = nullptr;
  std::string sql_;
};

// BEGIN IMMEDIATE (the write lock at once, so two writers queue rather than deadlock) ...
// COMMIT; rolled back when it goes out of scope uncommitted.
class Transaction {
 public:
  explicit Transaction(SqliteDb& db);
  ~Transaction();
  Transaction(const Transaction&) = delete;
  Transaction& operator=(const Transaction&) = delete;
  void commit();

 private:
  SqliteDb& db_;
  bool done_ = false;
};

}  // namespace bench
