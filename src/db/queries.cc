#include "src/db/queries.h"

#include <algorithm>
#include <cstdlib>

#include "src/db/sqlite.h"
#include "src/util/error.h"
#include "src/util/text.h"

namespace bench {

QueryTable runQuery(const SqliteDb& db, const std::string& sql, const std::vector<std::string>& params) {
  Statement st(db, sql);
  for (std::size_t i = 0; i < params.size(); ++i) st.bind(static_cast<int>(i + 1), params[i]);
  QueryTable t;
  for (int c = 0; c < st.columns(); ++c) t.columns.push_back(st.name(c));
  while (st.step()) {
    std::vector<std::string> row;
    for (int c = 0; c < st.columns(); ++c) row.push_back(st.isNull(c) ? std::string() : st.text(c));
    t.rows.push_back(std::move(row));
  }
  return t;
}

const std::vector<NamedQuery>& namedQueries() {
  static const std::vector<NamedQuery> q = {
      {"cells", "",
       "every cell (dataset, pipeline): its sessions, and in the latest one its repeats, how many succeeded, its mean ATE, registered share and wall time"},
      {"history", "--cell DATASET/PIPELINE [--metric KEY]",
       "one cell over its sessions: when, revision, repeats, succeeded, mean, min and max of the figure (ate_rmse unless --metric)"},
      {"revision", "--revision REV",
       "every run of a harness revision (a prefix, as git describe prints it): cell, repeat, status, reason, ATE, wall time, folder"},
      {"figures", "--cell DATASET/PIPELINE", "every figure of a cell's runs by its key, one row per run and key"},
  };
  return q;
}

namespace {
std::pair<std::string, std::string> splitCell(const std::string& cell, const std::string& query) {
  std::string d, p;
  if (!splitCellName(cell, d, p)) throw Error("bench db query " + query + ": needs --cell DATASET/PIPELINE");
  return {d, p};
}
}  // namespace

std::pair<std::string, std::vector<std::string>> namedQuerySql(const std::string& name, const std::string& cell, const std::string& metric,
                                                               const std::string& revision) {
  if (name == "cells")
    return {R"(WITH last AS (SELECT r.dataset, r.pipeline, max(s.started_utc) AS started FROM runs r JOIN sessions s ON s.id = r.session_id
                            GROUP BY r.dataset, r.pipeline),
                 n AS (SELECT r.dataset, r.pipeline, count(DISTINCT r.session_id) AS sessions FROM runs r GROUP BY r.dataset, r.pipeline)
          SELECT l.dataset, l.pipeline, n.sessions, l.started AS latest, min(r.revision) AS revision, count(r.id) AS runs,
                 sum(r.status = 'ok') AS ok,
                 avg(CASE WHEN r.status = 'ok' THEN (SELECT f.value FROM figures f WHERE f.run_id = r.id AND f.pointer = '/eval/ape/translation_m/rmse') END) AS ate_rmse,
                 avg(CASE WHEN r.status = 'ok' THEN (SELECT f.value FROM figures f WHERE f.run_id = r.id AND f.pointer = '/eval/registered/fraction') END) AS registered,
                 avg(r.wall_s) AS wall_s
          FROM last l JOIN n ON n.dataset = l.dataset AND n.pipeline = l.pipeline
               JOIN runs r ON r.dataset = l.dataset AND r.pipeline = l.pipeline
               JOIN sessions s ON s.id = r.session_id AND s.started_utc = l.started
          GROUP BY l.dataset, l.pipeline ORDER BY l.dataset, l.pipeline)",
            {}};
  if (name == "history") {
    const auto [d, p] = splitCell(cell, name);
    return {R"(SELECT s.started_utc, r.revision, s.name, count(r.id) AS repeats, sum(r.status = 'ok') AS ok, ?3 AS metric,
                 avg(f.value) AS mean, min(f.value) AS min, max(f.value) AS max
          FROM runs r JOIN sessions s ON s.id = r.session_id
               LEFT JOIN metric_keys k ON k.key = ?3
               LEFT JOIN figures f ON f.run_id = r.id AND f.pointer = k.pointer AND r.status = 'ok'
          WHERE r.dataset = ?1 AND r.pipeline = ?2
          GROUP BY s.id ORDER BY s.started_utc, s.id)",
            {d, p, metric.empty() ? "ate_rmse" : metric}};
  }
  if (name == "revision") {
    if (revision.empty()) throw Error("bench db query revision: needs --revision REV");
    return {R"(SELECT r.dataset, r.pipeline, r.repeat, r.status, r.reason,
                 (SELECT f.value FROM figures f WHERE f.run_id = r.id AND f.pointer = '/eval/ape/translation_m/rmse') AS ate_rmse,
                 r.wall_s, r.revision, r.results_folder, r.run_dir
          FROM runs r WHERE substr(r.revision, 1, length(?1)) = ?1 ORDER BY r.results_folder, r.dataset, r.pipeline, r.repeat)",
            {revision}};
  }
  if (name == "figures") {
    const auto [d, p] = splitCell(cell, name);
    return {R"(SELECT s.started_utc, r.repeat, r.status, k.key, f.value, k.unit
          FROM runs r JOIN sessions s ON s.id = r.session_id JOIN figures f ON f.run_id = r.id JOIN metric_keys k ON k.pointer = f.pointer
          WHERE r.dataset = ?1 AND r.pipeline = ?2 ORDER BY s.started_utc, r.repeat, k.key)",
            {d, p}};
  }
  std::vector<std::string> names;
  for (const NamedQuery& q : namedQueries()) names.push_back(q.name);
  throw Error("bench db query: no query named '" + clip(name) + "' (" + joinNames(names) + ", or SQL: SELECT ...)");
}

namespace {
// Characters, not bytes: the columns line up with names and reasons in any language.
std::size_t utf8Chars(const std::string& s) {
  std::size_t n = 0;
  for (std::size_t i = 0; i < s.size(); ++n) i += std::max<std::size_t>(1, utf8Length(s, i));
  return n;
}

bool numeric(const std::string& s) {
  if (s.empty()) return false;
  char* end = nullptr;
  std::strtod(s.c_str(), &end);
  return end && *end == '\0';
}
}  // namespace

std::string queryText(const QueryTable& t) {
  std::vector<std::size_t> w(t.columns.size(), 0);
  for (std::size_t c = 0; c < t.columns.size(); ++c) {
    w[c] = utf8Chars(t.columns[c]);
    for (const auto& r : t.rows) w[c] = std::max(w[c], utf8Chars(r[c]));
  }
  auto cell = [&](const std::string& s, std::size_t c, bool right) {
    const std::string pad(w[c] - std::min(w[c], utf8Chars(s)), ' ');
    return right ? pad + s : s + pad;
  };
  auto trimmed = [](std::string line) {
    while (!line.empty() && line.back() == ' ') line.pop_back();
    return line + "\n";
  };
  std::string head;
  for (std::size_t c = 0; c < t.columns.size(); ++c) head += (c ? "  " : "") + cell(t.columns[c], c, false);
  std::string out = trimmed(head);
  for (const auto& r : t.rows) {
    std::string line;
    for (std::size_t c = 0; c < r.size(); ++c) line += (c ? "  " : "") + cell(r[c], c, numeric(r[c]));
    out += trimmed(line);
  }
  out += "(" + std::to_string(t.rows.size()) + (t.rows.size() == 1 ? " row)\n" : " rows)\n");
  return out;
}

std::string queryCsv(const QueryTable& t) {
  auto field = [](const std::string& s) {
    if (s.find_first_of(",\"\r\n") == std::string::npos) return s;
    std::string q = "\"";
    for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
    return q + "\"";
  };
  std::string out;
  for (std::size_t c = 0; c < t.columns.size(); ++c) out += (c ? "," : "") + field(t.columns[c]);
  out += "\r\n";
  for (const auto& r : t.rows) {
    for (std::size_t c = 0; c < r.size(); ++c) out += (c ? "," : "") + field(r[c]);
    out += "\r\n";
  }
  return out;
}

}  // namespace bench
