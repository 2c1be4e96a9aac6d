// bench db import|query|info: the results database (docs/history.md).
#include <cctype>
#include <cstdio>
#include <filesystem>

#include "src/cli/args.h"
#include "src/cli/commands.h"
#include "src/cli/help.h"
#include "src/db/queries.h"
#include "src/db/results_db.h"
#include "src/db/schema.h"

namespace bench {

namespace {

std::string queryList() {
  std::string s;
  for (const NamedQuery& q : namedQueries()) {
    std::string head = "  " + q.name + (q.args.empty() ? "" : " " + q.args);
    if (head.size() < 44) head += std::string(44 - head.size(), ' ');
    s += head + " " + q.doc + "\n";
  }
  return s;
}

int dbImport(const Args& a) {
  const auto& folders = a.positional();
  if (folders.size() < 2) throw Error("usage: bench db import RESULTS/NAME... [--db FILE] (bench db --help)");
  // Default: the database beside the first folder (RESULTS/bench.db).
  const std::string path = a.text("db", defaultDatabasePath(std::filesystem::path(folders[1]).lexically_normal().parent_path().string()));
  const auto db = ResultsDb::openForWriting(path);
  int added = 0, already = 0, skipped = 0;
  for (std::size_t i = 1; i < folders.size(); ++i) {
    const ImportResult r = db->importFolder(folders[i]);
    for (const std::string& s : r.skipped) std::fprintf(stderr, "%s: %s (not recorded)\n", folders[i].c_str(), s.c_str());
    std::printf("%s: %d run%s recorded, %d already there\n", folders[i].c_str(), r.added, r.added == 1 ? "" : "s", r.already);
    added += r.added;
    already += r.already;
    skipped += static_cast<int>(r.skipped.size());
  }
  if (folders.size() > 2) std::printf("%s: %d runs recorded, %d already there\n", path.c_str(), added, already);
  return skipped > 0 ? 1 : 0;
}

int dbQuery(const Args& a) {
  if (a.positional().size() != 2) throw Error("usage: bench db query NAME|SQL [--cell D/P] [--metric KEY] [--revision REV] [--csv] [--db FILE]");
  const auto db = ResultsDb::openForReading(a.text("db", defaultDatabasePath("results")));
  const std::string q = a.positional()[1];
  QueryTable t;
  std::string word = q.substr(0, q.find_first_of(" \t\n("));
  for (char& c : word) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (word == "select" || word == "with" || word == "pragma" || word == "explain") {
    t = runQuery(db->sql(), q);  // the database is open read-only: SQL can look, never change
  } else {
    const auto [sql, params] = namedQuerySql(q, a.text("cell", ""), a.text("metric", ""), a.text("revision", ""));
    t = runQuery(db->sql(), sql, params);
  }
  std::fputs((a.flag("csv") ? queryCsv(t) : queryText(t)).c_str(), stdout);
  return 0;
}

int dbInfo(const Args& a) {
  const std::string path = a.text("db", defaultDatabasePath("results"));
  const auto db = ResultsDb::openForReading(path);
  const QueryTable t = runQuery(db->sql(),
                                "SELECT (SELECT count(*) FROM sessions), (SELECT count(*) FROM runs), (SELECT count(*) FROM figures), "
                                "(SELECT count(DISTINCT dataset || '/' || pipeline) FROM runs), (SELECT min(started_utc) FROM sessions), "
                                "(SELECT max(started_utc) FROM sessions)");
  const auto& r = t.rows.at(0);
  std::printf("%s: schema %d; %s sessions, %s runs of %s cells, %s figures; %s .. %s\n", path.c_str(), schemaVersion(db->sql()), r[0].c_str(),
              r[1].c_str(), r[3].c_str(), r[2].c_str(), r[4].empty() ? "-" : r[4].c_str(), r[5].empty() ? "-" : r[5].c_str());
  return 0;
}

}  // namespace

int cmdDb(int argc, char** argv) {
  if (printHelp(argc, argv, "db", {{"named_queries", queryList()}})) return 0;
  const Args a(argc, argv, 2, {"csv"}, {"db", "cell", "metric", "revision"});
  const std::string sub = a.positional().empty() ? "" : a.positional()[0];
  if (sub == "import") return dbImport(a);
  if (sub == "query") return dbQuery(a);
  if (sub == "info") return dbInfo(a);
  throw Error("usage: bench db import|query|info ... (bench db --help)");
}

}  // namespace bench
