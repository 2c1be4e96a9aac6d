#include <unistd.h>

#include <climits>
#include <cstdio>
#include <cstdlib>
#include <algorithm>
#include <filesystem>
#include <memory>
#include <optional>

#include "src/cli/args.h"
#include "src/cli/commands.h"
#include "src/cli/help.h"
#include "src/cli/run_request.h"
#include "src/config/config.h"
#include "src/config/config_sources.h"
#include "src/data/catalog.h"
#include "src/data/fetch.h"
#include "src/db/results_db.h"
#include "src/db/reuse.h"
#include "src/report/compare.h"
#include "src/report/summary.h"
#include "src/report/terminal_summary.h"
#include "src/runner/cell_main.h"
#include "src/runner/run_cell.h"
#include "src/runner/run_matrix.h"
#include "src/runner/slurm_executor.h"
#include "src/util/parallel.h"

namespace bench {
namespace {
void writeTables(const std::string& run_dir) { writeSummary(run_dir); }

// Records the folder's finished runs in the results database (docs/history.md). The run folders
// are the record: a database that cannot be written is said, and `bench db import` adds the runs
// later; it never fails the run.
std::string recordRuns(const std::string& db_path, const std::string& dir) {
  if (db_path.empty() || !std::filesystem::exists(std::filesystem::path(dir) / "manifest.json")) return "";
  try {
    const ImportResult r = ResultsDb::openForWriting(db_path)->importFolder(dir);
    std::string s = "  database: " + db_path + " (" + std::to_string(r.added) + " runs recorded" +
                    (r.reused ? ", " + std::to_string(r.reused) + " reused (recorded before)" : std::string()) + ")\n";
    for (const std::string& k : r.skipped) s += "  database: not recorded: " + k + "\n";
    return s;
  } catch (const std::exception& e) {
    return std::string("  database: NOT RECORDED: ") + e.what() + " (the runs are in their folders; bench db import " + dir + " records them)\n";
  }
}

std::string databaseOption(const Args& a, const std::string& output_root) {
  if (a.flag("no-db")) return "";
  return a.text("db", defaultDatabasePath(output_root));
}

int finish(const std::string& name, const std::string& dir, const MatrixResult& r, bool quiet, const std::string& db_path) {
  const std::string recorded = r.complete || r.interrupted ? recordRuns(db_path, dir) : "";
  const bool tables = r.tables_error.empty() && (r.complete || r.interrupted) && std::filesystem::exists(std::filesystem::path(dir) / "summary.json");
  if (tables && !quiet) {
    try {
      std::fputs(("\n" + terminalSummary(loadSummary(dir)) + "\n").c_str(), stdout);
      std::fflush(stdout);
    } catch (const std::exception& e) {
      std::fprintf(stderr, "(no summary on the terminal: %s)\n", e.what());
    }
  }
  std::fprintf(stderr, "%s: %d runs, %d ran, %d skipped, %d failed%s%s", name.c_str(), r.total, r.ran, r.skipped, r.failed,
               r.reused ? (", " + std::to_string(r.reused) + " reused").c_str() : "",
               r.interrupted ? ", INTERRUPTED (finished runs kept; --resume continues)" : "");
  if (r.aborted) std::fprintf(stderr, ", STOPPED: %s (no more runs were started; --resume continues)", r.message.c_str());
  if (!r.tables_error.empty())
    std::fprintf(stderr, "; %s\n", r.tables_error.c_str());
  else if (r.complete || tables)
    std::fprintf(stderr, "\n  tables: %s/summary.md\n  report: %s/index.html\n", dir.c_str(), dir.c_str());
  else
    std::fprintf(stderr, "; NOT COMPLETE: %s\n", r.message.c_str());
  if (!recorded.empty()) std::fputs(recorded.c_str(), stderr);
  if (r.interrupted) return 130;
  if (!r.complete) return 3;
  if (r.aborted || !r.tables_error.empty()) return 2;
  return r.failed > 0 ? 1 : 0;
}
}  // namespace

int cmdRun(int argc, char** argv) {
  if (printHelp(argc, argv, "run")) return 0;
  RunRequest q = readRunRequest(argc, argv);
  const Args& a = q.args;
  RunConfig& cfg = q.cfg;
  RunOptions& opt = q.opt;
  const DataStore store = DataStore::fromEnvironment();
  if (a.flag("fetch")) {
    FetchOptions fetch = FetchOptions::fromEnvironment();
    fetch.download.quiet = a.flag("quiet");
    for (const std::string& name : missingSources(cfg, store)) fetchDataset(store, defaultCatalog().at(name), fetch);
  }
  useSources(cfg, store);
  if (a.flag("dry-run")) return printDryRun(cfg, opt);
  const std::string db_path = databaseOption(a, cfg.output);
  // reuse: true puts recorded runs back from the database (docs/history.md, "Reuse"); without
  // one (a first night, --no-db) they run.
  std::unique_ptr<ResultsDb> reuse_db;
  const bool reuse = std::any_of(cfg.pipelines.begin(), cfg.pipelines.end(), [](const PipelineSpec& p) { return p.reuse; });
  if (reuse && !db_path.empty() && std::filesystem::exists(db_path)) {
    reuse_db = ResultsDb::openForReading(db_path);
    opt.reuse = [&](const std::string& dataset, const std::string& pipeline, const std::string& dir, const nlohmann::json& identity,
                    const nlohmann::json& versions) {
      const std::optional<ReusedRun> r = reuseRecordedRun(*reuse_db, dataset, pipeline, identity, versions, dir);
      return r ? r->from + (r->files ? "" : "; its files are gone, the figures only") : std::string();
    };
  }
  const MatrixResult r = runMatrix(cfg, opt, writeTables);
  reuse_db.reset();
  return finish(cfg.name, cfg.runDir(), r, a.flag("quiet"), db_path);
}

int cmdCollect(int argc, char** argv) {
  if (printHelp(argc, argv, "collect")) return 0;
  const Args a(argc, argv, 2, {"no-db"}, {"db"});
  if (a.positional().size() != 1) {
    std::fputs(commandHelp("collect").c_str(), stdout);
    return 2;
  }
  const std::string dir = a.positional()[0];
  const MatrixResult r = collectRun(dir, true, writeTables);
  return finish(dir, dir, r, false, databaseOption(a, std::filesystem::path(dir).lexically_normal().parent_path().string()));
}

int cmdCell(int argc, char** argv) {
  if (argc != 3) throw Error("usage: bench _cell SPEC.json (internal: one isolated run)");
  return cellMain(argv[2]);
}

int cmdTask(int argc, char** argv) {
  if (argc != 4) throw Error("usage: bench _task TASKS.json INDEX (internal: one SLURM array task)");
  return slurmTaskMain(argv[2], std::atoi(argv[3]));
}

}  // namespace bench
