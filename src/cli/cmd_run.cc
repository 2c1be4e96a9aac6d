#include <unistd.h>

#include <climits>
#include <cstdio>
#include <cstdlib>
#include <filesystem>

#include "src/cli/args.h"
#include "src/cli/commands.h"
#include "src/config/config.h"
#include "src/config/config_sources.h"
#include "src/report/compare.h"
#include "src/report/summary.h"
#include "src/report/terminal_summary.h"
#include "src/runner/run_cell.h"
#include "src/runner/run_matrix.h"
#include "src/runner/slurm_executor.h"
#include "src/util/parallel.h"

namespace bench {
namespace {
std::string selfExe() {
  char exe[PATH_MAX] = {0};
  const ssize_t n = ::readlink("/proc/self/exe", exe, sizeof exe - 1);
  if (n <= 0) throw Error("cannot find the bench executable (/proc/self/exe)");
  return exe;
}

void writeTables(const std::string& run_dir) { writeSummary(run_dir); }

int finish(const std::string& name, const std::string& dir, const MatrixResult& r, bool quiet) {
  const bool tables = r.tables_error.empty() && (r.complete || r.interrupted) && std::filesystem::exists(std::filesystem::path(dir) / "summary.json");
  if (tables && !quiet) {
    try {
      std::fputs(("\n" + terminalSummary(loadSummary(dir)) + "\n").c_str(), stdout);
      std::fflush(stdout);
    } catch (const std::exception& e) {
      std::fprintf(stderr, "(no summary on the terminal: %s)\n", e.what());
    }
  }
  std::fprintf(stderr, "%s: %d runs, %d ran, %d skipped, %d failed%s", name.c_str(), r.total, r.ran, r.skipped, r.failed,
               r.interrupted ? ", INTERRUPTED (finished runs kept; --resume continues)" : "");
  if (r.aborted) std::fprintf(stderr, ", STOPPED: %s (no more runs were started; --resume continues)", r.message.c_str());
  if (!r.tables_error.empty())
    std::fprintf(stderr, "; %s\n", r.tables_error.c_str());
  else if (r.complete || tables)
    std::fprintf(stderr, "\n  tables: %s/summary.md\n  report: %s/index.html\n", dir.c_str(), dir.c_str());
  else
    std::fprintf(stderr, "; NOT COMPLETE: %s\n", r.message.c_str());
  if (r.interrupted) return 130;
  if (!r.complete) return 3;
  if (r.aborted || !r.tables_error.empty()) return 2;
  return r.failed > 0 ? 1 : 0;
}
}  // namespace

int cmdRun(int argc, char** argv) {
  if (wantsHelp(argc, argv)) {
    std::printf(
        "bench run CONFIG.yaml [--resume] [--fetch] [--wait] [--quiet] [--executor local|slurm] [--jobs N] [--dry-run]\n\n"
        "  --resume          skip runs that already succeeded with the same identity (dataset, data, pipeline,\n"
        "                    evaluation, seed, binary); rerun failed, missing and changed ones. A run of another\n"
        "                    identity, and a run the config no longer has, is moved to RESULTS/NAME/stale/\n"
        "  --fetch           fetch the datasets the config names by catalogue entry (source:) that are not in the\n"
        "                    cache yet (bench data fetch), before any run starts; without it a missing one is an error\n"
        "  --wait            when another bench holds the results folder, wait for it (default: refuse)\n"
        "  --quiet           no progress on stderr and no summary table at the end (only the last lines)\n"
        "  --executor E      local (default; or the config's executor.type) or slurm: one sbatch array job,\n"
        "                    one task per run, followed with squeue; results merged into the same tables\n"
        "  --jobs N          local: up to N isolated runs at once (default 1); a run without a declared thread\n"
        "                    count gets cores / N threads, and runs start only while their threads fit the cores\n"
        "  --dry-run         print what would run (for slurm: the job script) and write nothing\n\n"
        "SLURM assumes a shared filesystem: the results folder, the datasets and this binary at the same\n"
        "paths on every node. Options in the config's executor.slurm block (partition, time, cpus_per_task,\n"
        "mem, max_parallel, sbatch: [extra options], job_name, poll_seconds). See docs/slurm.md.\n");
    return 0;
  }
  const Args a(argc, argv, 2, {"resume", "quiet", "dry-run", "wait", "fetch"}, {"jobs", "executor"});
  if (a.positional().size() != 1) throw Error("bench run takes one config file (bench run --help)");
  RunConfig cfg = loadConfig(a.positional()[0]);
  FetchOptions fetch = FetchOptions::fromEnvironment();
  fetch.download.quiet = a.flag("quiet");
  ensureSources(cfg, a.flag("fetch"), DataStore::fromEnvironment(), fetch);
  RunOptions opt;
  opt.resume = a.flag("resume");
  opt.progress = !a.flag("quiet");
  opt.dry_run = a.flag("dry-run");
  opt.wait = a.flag("wait");
  opt.executor = cfg.executor;
  opt.executor.type = a.text("executor", cfg.executor.type);
  if (opt.executor.type != "local" && opt.executor.type != "slurm")
    throw Error("--executor: unknown executor '" + opt.executor.type + "' (local, slurm)");
  opt.executor.jobs = static_cast<int>(a.integer("jobs", cfg.executor.jobs, 1, maxThreads()));
  opt.exe = selfExe();
  const MatrixResult r = runMatrix(cfg, opt, writeTables);
  if (opt.dry_run) {
    std::fputs(r.dry_run.c_str(), stdout);
    return 0;
  }
  return finish(cfg.name, cfg.runDir(), r, a.flag("quiet"));
}

int cmdCollect(int argc, char** argv) {
  if (wantsHelp(argc, argv) || argc != 3) {
    std::printf(
        "bench collect RUN_DIR\n\n"
        "Merges a run folder whose runs went to SLURM: asks sacct (or scontrol) about every task, records\n"
        "the tasks SLURM killed (time limit, memory, node failure) as failed runs with the reason, and\n"
        "writes the summary tables once no task is pending or running. Exit 3 while tasks are active.\n");
    return wantsHelp(argc, argv) ? 0 : 2;
  }
  const std::string dir = argv[2];
  const MatrixResult r = collectRun(dir, true, writeTables);
  return finish(dir, dir, r, false);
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
