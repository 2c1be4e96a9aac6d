#include <unistd.h>

#include <climits>
#include <cstdio>
#include <cstring>

#include "src/cli/args.h"
#include "src/cli/commands.h"
#include "src/config/config.h"
#include "src/runner/run_cell.h"
#include "src/runner/run_matrix.h"

namespace bench {

int cmdRun(int argc, char** argv) {
  if (wantsHelp(argc, argv)) {
      std::printf("bench run CONFIG.yaml [--resume] [--quiet] [--jobs N]\n\n"
                  "  --resume   skip runs that already succeeded (rerun failed and missing ones)\n"
                  "  --quiet    no progress on stderr\n"
                  "  --jobs N   up to N isolated runs at once (default 1); a run without a declared thread\n"
                  "             count gets cores / N threads, and runs start only while their threads fit the cores\n");
      return 0;
    }
  const Args a(argc, argv, 2, {"resume", "quiet"}, {"jobs"});
  if (a.positional().size() != 1) throw Error("bench run takes one config file (bench run --help)");
  const RunConfig cfg = loadConfig(a.positional()[0]);
  RunOptions opt;
  opt.resume = a.flag("resume");
  opt.progress = !a.flag("quiet");
  opt.jobs = static_cast<int>(a.number("jobs", 1));
  if (opt.jobs < 1) throw Error("--jobs must be at least 1");
  char exe[PATH_MAX] = {0};
  const ssize_t n = ::readlink("/proc/self/exe", exe, sizeof exe - 1);
  if (n <= 0) throw Error("cannot find the bench executable (/proc/self/exe)");
  opt.exe = exe;
  const MatrixResult r = runMatrix(cfg, opt);
  std::fprintf(stderr, "%s: %d runs, %d ran, %d skipped, %d failed%s; tables in %s/summary.md\n", cfg.name.c_str(), r.total, r.ran,
               r.skipped, r.failed, r.interrupted ? ", INTERRUPTED (finished runs kept; --resume continues)" : "",
               cfg.runDir().c_str());
  if (r.interrupted) return 130;
  return r.failed > 0 ? 1 : 0;
}

int cmdCell(int argc, char** argv) {
  if (argc != 3) throw Error("usage: bench _cell SPEC.json (internal: one isolated run)");
  return cellMain(argv[2]);
}

}  // namespace bench
