// bench history: each cell's figure over its sessions in the results database, with its steps
// and what changed at each (docs/history.md).
#include <cstdio>

#include "src/cli/args.h"
#include "src/cli/commands.h"
#include "src/cli/help.h"
#include "src/db/results_db.h"
#include "src/history/history_model.h"
#include "src/history/history_views.h"
#include "src/io/atomic_file.h"
#include "src/util/text.h"

namespace bench {

int cmdHistory(int argc, char** argv) {
  if (printHelp(argc, argv, "history")) return 0;
  const Args a(argc, argv, 2, {}, {"db", "cell", "metric", "html", "window"});
  if (!a.positional().empty()) throw Error("bench history takes no positional arguments (bench history --help)");
  HistoryOptions o;
  const std::string cell = a.text("cell", "");
  if (!cell.empty() && !splitCellName(cell, o.dataset, o.pipeline)) throw Error("--cell takes DATASET/PIPELINE, not '" + clip(cell) + "'");
  o.metric = a.text("metric", o.metric);
  o.window = static_cast<int>(a.integer("window", o.window, 3, 1000));
  const std::string path = a.text("db", defaultDatabasePath("results"));
  const auto db = ResultsDb::openForReading(path);
  const std::vector<CellHistory> cells = cellHistories(*db, o);
  if (!cell.empty() && cells.empty()) throw Error(path + ": no runs of " + cell + " (bench db query cells lists the cells)");
  if (a.has("html")) {
    writeFileAtomic(a.text("html", ""), historyHtml(cells, "History: " + (cell.empty() ? std::string("every cell") : cell), path));
    std::fprintf(stderr, "history: %s\n", a.text("html", "").c_str());
  } else {
    std::fputs(historyText(cells).c_str(), stdout);
  }
  return 0;
}

}  // namespace bench
