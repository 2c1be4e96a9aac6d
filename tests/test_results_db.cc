// The results database (#43): a run recorded once however often its folder is imported, every
// figure of its metrics.json by pointer and by key, failed runs with their reason; two writers
// at once both record; a writer killed mid-import leaves whole runs only; a file that is not a
// results database (garbage, another program's SQLite, a newer schema) is an error and is left
// byte for byte as it was; an older schema is migrated with its runs kept; the named queries.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <thread>

#include "src/db/queries.h"
#include "src/db/results_db.h"
#include "src/db/schema.h"
#include "src/db/sqlite.h"
#include "src/io/json_file.h"
#include "src/util/text.h"
#include "tests/results_fixture.h"
#include "tests/test_paths.h"

namespace bench {
namespace {
namespace fs = std::filesystem;
using testing_results::Cell;
using testing_results::makeFolder;

long long count(const ResultsDb& db, const std::string& sql) { return std::stoll(runQuery(db.sql(), sql).rows.at(0).at(0)); }

TEST(ResultsDb, AFolderImportedTwiceIsRecordedOnce) {
  const std::string root = scratchDir("db-twice");
  const std::string f =
      makeFolder(root, "nightly", "2026-12-01T02:00:00Z", "abc1234", {{"ring", "sfm", {0.010, 0.012, NAN}}, {"ring", "colmap", {0.02}}});
  const auto db = ResultsDb::openForWriting(defaultDatabasePath(root));
  ImportResult r = db->importFolder(f);
  EXPECT_EQ(r.added, 4);
  EXPECT_EQ(r.already, 0);
  r = db->importFolder(f);
  EXPECT_EQ(r.added, 0);
  EXPECT_EQ(r.already, 4);
  EXPECT_EQ(count(*db, "SELECT count(*) FROM runs"), 4);
  EXPECT_EQ(count(*db, "SELECT count(*) FROM sessions"), 1);

  const std::vector<StoredRun> runs = db->runs("ring", "sfm");
  ASSERT_EQ(runs.size(), 3u);
  EXPECT_EQ(runs[0].repeat, 0);
  EXPECT_EQ(runs[0].revision, "abc1234");
  EXPECT_EQ(runs[0].machine, "vm (AMD EPYC, 2 cores)");
  EXPECT_EQ(runs[0].run_dir, "runs/ring/sfm/rep-0");
  EXPECT_DOUBLE_EQ(runs[0].figures.at("ate_rmse"), 0.010);
  EXPECT_DOUBLE_EQ(runs[1].figures.at("ate_rmse"), 0.012);
  EXPECT_DOUBLE_EQ(runs[1].figures.at("wall_time"), 3.5);
  EXPECT_DOUBLE_EQ(runs[1].figures.at("registered"), 1.0);
  EXPECT_EQ(runs[2].status, "failed");
  EXPECT_EQ(runs[2].reason, "evaluation: only 2 matched poses");
  EXPECT_EQ(runs[2].figures.count("ate_rmse"), 0u) << "a failed run has no ATE, never a 0";
  EXPECT_EQ(runs[0].spec["pipeline"]["params"]["ratio"], 0.8);
  EXPECT_EQ(runs[0].versions["colmap"], "3.8");
  // Every number by its pointer, arrays not: rmse, mean, registered fraction and count, seed,
  // repeat, the identity's seed, wall, cpu, rss.
  EXPECT_EQ(
      count(*db, "SELECT count(*) FROM figures f JOIN runs r ON r.id = f.run_id WHERE r.dataset = 'ring' AND r.pipeline = 'sfm' AND r.repeat = 0"),
      10);
  EXPECT_EQ(count(*db, "SELECT count(*) FROM figures WHERE pointer LIKE '/eval/alignment%'"), 0);
  EXPECT_DOUBLE_EQ(
      std::stod(runQuery(db->sql(), "SELECT value FROM figures WHERE pointer = '/eval/ape/translation_m/mean' ORDER BY value LIMIT 1").rows[0][0]),
      0.9 * 0.010);

  // A rerun in the same folder (another metrics.json) is a new record; the first stays.
  makeFolder(root, "nightly", "2026-12-02T02:00:00Z", "def5678", {{"ring", "sfm", {0.011}}});
  r = db->importFolder(f);
  EXPECT_EQ(r.added, 1);
  EXPECT_EQ(r.already, 3);
  EXPECT_EQ(count(*db, "SELECT count(*) FROM sessions"), 2);
}

TEST(ResultsDb, AnUnreadableRunIsNamedAndTheOthersRecorded) {
  const std::string root = scratchDir("db-unreadable");
  const std::string f = makeFolder(root, "n", "2026-12-01T02:00:00Z", "abc", {{"ring", "sfm", {0.01, 0.02}}});
  writeText(f + "/runs/ring/sfm/rep-1", "metrics.json", "{ not json");
  const auto db = ResultsDb::openForWriting(root + "/bench.db");
  const ImportResult r = db->importFolder(f);
  EXPECT_EQ(r.added, 1);
  ASSERT_EQ(r.skipped.size(), 1u);
  EXPECT_NE(r.skipped[0].find("runs/ring/sfm/rep-1: metrics.json unreadable"), std::string::npos) << r.skipped[0];
  EXPECT_NE(errorOf([&] { db->importFolder(root + "/nothing"); }).find("not a results folder"), std::string::npos);
}

TEST(ResultsDb, TwoWritersAtOnceBothRecord) {
  const std::string root = scratchDir("db-concurrent");
  std::vector<std::string> folders;
  for (int k = 0; k < 2; ++k) {
    std::vector<Cell> cells;
    for (int c = 0; c < 20; ++c) cells.push_back({"set" + std::to_string(c), "p" + std::to_string(k), {0.01, 0.02, 0.03}, 40});
    folders.push_back(makeFolder(root, "night" + std::to_string(k), "2026-12-0" + std::to_string(k + 1) + "T02:00:00Z", "abc", cells));
  }
  const std::string path = root + "/bench.db";
  std::vector<pid_t> kids;
  for (const std::string& f : folders) {
    const pid_t pid = fork();
    ASSERT_GE(pid, 0);
    if (pid == 0) {  // each writer opens the database itself, as two bench runs would
      int rc = 0;
      try {
        ResultsDb::openForWriting(path)->importFolder(f);
      } catch (const std::exception& e) {
        std::fprintf(stderr, "writer: %s\n", e.what());
        rc = 1;
      }
      _exit(rc);
    }
    kids.push_back(pid);
  }
  for (pid_t p : kids) {
    int status = 0;
    ASSERT_EQ(waitpid(p, &status, 0), p);
    EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << "a writer failed (see its message above)";
  }
  const auto db = ResultsDb::openForReading(path);
  EXPECT_EQ(count(*db, "SELECT count(*) FROM runs"), 120);
  EXPECT_EQ(count(*db, "SELECT count(*) FROM sessions"), 2);
}

TEST(ResultsDb, AWriterKilledMidImportLeavesWholeRunsOnly) {
  const std::string root = scratchDir("db-kill");
  std::vector<Cell> cells;
  for (int c = 0; c < 400; ++c) cells.push_back({"set" + std::to_string(c), "sfm", {0.01, 0.02}, 150});
  const std::string f = makeFolder(root, "night", "2026-12-01T02:00:00Z", "abc", cells);
  const std::string path = root + "/bench.db";
  ResultsDb::openForWriting(path);  // made (and migrated) before the writer starts
  const pid_t pid = fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    try {
      ResultsDb::openForWriting(path)->importFolder(f);
    } catch (...) {
    }
    _exit(0);
  }
  // Killed as soon as a first run is visible: far from the end of 800.
  long long seen = 0;
  for (int i = 0; i < 20000 && seen == 0; ++i) {
    std::this_thread::sleep_for(std::chrono::microseconds(500));
    try {
      seen = count(*ResultsDb::openForReading(path), "SELECT count(*) FROM runs");
    } catch (const Error&) {
    }
  }
  kill(pid, SIGKILL);
  int status = 0;
  waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFSIGNALED(status)) << "the writer finished before it could be killed";
  {
    const auto db = ResultsDb::openForReading(path);
    const long long runs = count(*db, "SELECT count(*) FROM runs");
    EXPECT_GE(runs, 1);
    EXPECT_LT(runs, 800) << "killed mid-import";
    // Every recorded run has all its figures (10 + the 150 extra), never some of them.
    EXPECT_EQ(count(*db,
                    "SELECT count(*) FROM (SELECT r.id, count(f.pointer) AS n FROM runs r LEFT JOIN figures f ON f.run_id = r.id "
                    "GROUP BY r.id HAVING n != 160)"),
              0);
  }
  // The next import records the rest.
  const ImportResult r = ResultsDb::openForWriting(path)->importFolder(f);
  EXPECT_EQ(r.added + r.already, 800);
  EXPECT_GT(r.already, 0);
  EXPECT_EQ(count(*ResultsDb::openForReading(path), "SELECT count(*) FROM runs"), 800);
}

TEST(ResultsDb, WhatIsNotAResultsDatabaseIsAnErrorAndLeftAsItIs) {
  const std::string root = scratchDir("db-corrupt");
  const std::string garbage = writeText(root, "bench.db", "this is not a database\n" + std::string(5000, 'x'));
  const std::string before = readFile(garbage);
  for (int mode = 0; mode < 2; ++mode) {
    const std::string e = errorOf([&] {
      if (mode == 0) ResultsDb::openForWriting(garbage);
      if (mode == 1) ResultsDb::openForReading(garbage);
    });
    EXPECT_NE(e.find("bench.db: not a usable SQLite database"), std::string::npos) << e;
    EXPECT_NE(e.find("left as it is"), std::string::npos) << e;
  }
  EXPECT_EQ(readFile(garbage), before) << "never overwritten";
  EXPECT_FALSE(fs::exists(garbage + "-wal"));

  // A SQLite file of another program.
  const std::string other = root + "/other.db";
  {
    SqliteDb s(other, SqliteDb::Mode::ReadWrite);
    s.exec("CREATE TABLE photos(id INTEGER, name TEXT)");
  }
  const std::string e = errorOf([&] { ResultsDb::openForWriting(other); });
  EXPECT_NE(e.find("not a bench results database (its tables: photos)"), std::string::npos) << e;
  SqliteDb s(other, SqliteDb::Mode::ReadOnly);
  EXPECT_EQ(runQuery(s, "SELECT group_concat(name) FROM sqlite_master").rows[0][0], "photos") << "nothing added";
  EXPECT_EQ(runQuery(s, "PRAGMA journal_mode").rows[0][0], "delete") << "its journal left as it was";
}

TEST(ResultsDb, ANewerSchemaIsRefusedAnOlderOneMigrated) {
  const std::string root = scratchDir("db-schema");
  const std::string f = makeFolder(root, "n", "2026-12-01T02:00:00Z", "abc", {{"ring", "sfm", {0.01}}});
  const std::string newer = root + "/newer.db";
  {
    SqliteDb s(newer, SqliteDb::Mode::ReadWrite);
    s.exec("PRAGMA user_version = 99");
  }
  EXPECT_NE(errorOf([&] {
              ResultsDb::openForWriting(newer);
            }).find("made by a newer bench (this one knows up to " + std::to_string(currentSchemaVersion())),
            std::string::npos);

  // A database of schema 1 (before the metric keys): its runs stay and are read by key after.
  const std::string old = root + "/old.db";
  {
    SqliteDb s(old, SqliteDb::Mode::ReadWrite);
    for (const std::string& sql : schemaMigrations()[0]) s.exec(sql);
    s.exec("PRAGMA user_version = 1");
    s.exec("INSERT INTO sessions VALUES(1, '/r/n', 'n', '2026-11-30T02:00:00Z', 'old1', 'vm', 'h', '{}')");
    s.exec(
        "INSERT INTO runs(id, session_id, results_folder, run_dir, dataset, pipeline, dataset_type, pipeline_type, repeat, seed, identity, "
        "id_dataset, id_data, id_pipeline, id_evaluation, revision, cell_identity, status, reason, diverged, partial, finished_utc, "
        "content_hash, metrics, spec, versions, recorded_utc) VALUES(1, 1, '/r/n', 'runs/ring/sfm/rep-0', 'ring', 'sfm', 'synthetic', 'sfm', "
        "0, 1, 'h', 'd', 'f', 'p', 'e', 'old1', 'c', 'ok', '', '', '', '2026-11-30T02:10:00Z', 'x', '{}', '{}', '{}', "
        "'2026-11-30T02:10:00Z')");
    s.exec("INSERT INTO figures VALUES(1, '/eval/ape/translation_m/rmse', 0.05)");
  }
  EXPECT_NE(errorOf([&] { ResultsDb::openForReading(old); }).find("schema 1 (this bench reads " + std::to_string(currentSchemaVersion())),
            std::string::npos);
  const auto db = ResultsDb::openForWriting(old);
  EXPECT_EQ(schemaVersion(db->sql()), currentSchemaVersion());
  db->importFolder(f);
  const std::vector<StoredRun> runs = db->runs("ring", "sfm");
  ASSERT_EQ(runs.size(), 2u);
  EXPECT_EQ(runs[0].revision, "old1");
  EXPECT_DOUBLE_EQ(runs[0].figures.at("ate_rmse"), 0.05);
  EXPECT_DOUBLE_EQ(runs[1].figures.at("ate_rmse"), 0.01);
}

TEST(ResultsDb, NamedQueriesAndCsv) {
  const std::string root = scratchDir("db-queries");
  const auto db = ResultsDb::openForWriting(root + "/bench.db");
  db->importFolder(makeFolder(root, "a", "2026-12-01T02:00:00Z", "rev1", {{"ring", "sfm", {0.010, 0.020}}, {"ring", "colmap", {0.03}}}));
  db->importFolder(makeFolder(root, "b", "2026-12-02T02:00:00Z", "rev2", {{"ring", "sfm", {0.012, NAN}}}));
  QueryTable t = runQuery(db->sql(), namedQuerySql("history", "ring/sfm", "", "").first, namedQuerySql("history", "ring/sfm", "", "").second);
  ASSERT_EQ(t.rows.size(), 2u);
  EXPECT_EQ(t.columns[1], "revision");
  EXPECT_EQ(t.rows[0][1], "rev1");
  EXPECT_DOUBLE_EQ(std::stod(t.rows[0][6]), 0.015);  // the mean of the session's two repeats
  EXPECT_EQ(t.rows[1][3], "2");                      // two repeats, one succeeded, its ATE alone
  EXPECT_EQ(t.rows[1][4], "1");
  EXPECT_DOUBLE_EQ(std::stod(t.rows[1][6]), 0.012);
  const auto cells = namedQuerySql("cells", "", "", "");
  t = runQuery(db->sql(), cells.first, cells.second);
  ASSERT_EQ(t.rows.size(), 2u);
  EXPECT_EQ(t.rows[1][1], "sfm");
  EXPECT_EQ(t.rows[1][2], "2");  // sessions
  EXPECT_EQ(t.rows[1][4], "rev2");
  const auto rev = namedQuerySql("revision", "", "", "rev1");
  EXPECT_EQ(runQuery(db->sql(), rev.first, rev.second).rows.size(), 3u);
  EXPECT_NE(errorOf([] { namedQuerySql("history", "ring", "", ""); }).find("needs --cell DATASET/PIPELINE"), std::string::npos);
  EXPECT_NE(errorOf([] { namedQuerySql("trend", "", "", ""); }).find("no query named 'trend'"), std::string::npos);
  QueryTable q;
  q.columns = {"a", "b"};
  q.rows = {{"x, y", "say \"hi\""}, {"", "3"}};
  EXPECT_EQ(queryCsv(q), "a,b\r\n\"x, y\",\"say \"\"hi\"\"\"\r\n,3\r\n");
  EXPECT_NE(queryText(q).find("(2 rows)"), std::string::npos);
  // Read-only: SQL can look, never change.
  const auto ro = ResultsDb::openForReading(root + "/bench.db");
  EXPECT_NE(errorOf([&] { runQuery(ro->sql(), "DELETE FROM runs"); }).find("readonly"), std::string::npos);
}

}  // namespace
}  // namespace bench
