#pragma once
// Queries of the results database: a few named ones (what a user asks most) and plain SQL, read
// only, as a table of text that prints aligned or as CSV (RFC 4180).
#include <string>
#include <vector>

namespace bench {

class SqliteDb;

struct QueryTable {
  std::vector<std::string> columns;
  std::vector<std::vector<std::string>> rows;  // NULL as ""
};

// SQL with `?` parameters bound in order as text.
QueryTable runQuery(const SqliteDb& db, const std::string& sql, const std::vector<std::string>& params = {});

struct NamedQuery {
  std::string name, args, doc;
};
// cells, history, revision, figures: what each takes and gives (for --help and docs).
const std::vector<NamedQuery>& namedQueries();
// The SQL and parameters of a named query; `cell` is DATASET/PIPELINE, `metric` a summary key,
// `revision` a harness revision (a prefix of it, as git describe prints). An unknown name or a
// missing argument is an error naming what it needs.
std::pair<std::string, std::vector<std::string>> namedQuerySql(const std::string& name, const std::string& cell, const std::string& metric,
                                                               const std::string& revision);

std::string queryText(const QueryTable& t);  // aligned columns, numbers right-aligned
std::string queryCsv(const QueryTable& t);

}  // namespace bench
