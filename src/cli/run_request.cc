#include "src/cli/run_request.h"

#include <cstdio>
#include <string>

#include "src/cli/help.h"
#include "src/config/config_sources.h"
#include "src/runner/dry_run.h"
#include "src/util/parallel.h"
#include "src/util/subprocess.h"

namespace bench {

RunRequest readRunRequest(int argc, char** argv) {
  const Args a(argc, argv, 2, {"resume", "quiet", "dry-run", "wait", "fetch", "no-db"}, {"jobs", "executor", "db"});
  if (a.positional().size() != 1) throw Error("bench run takes one config file (bench run --help)");
  RunRequest r{a, loadConfig(a.positional()[0]), RunOptions()};
  RunOptions& opt = r.opt;
  opt.resume = a.flag("resume");
  opt.progress = !a.flag("quiet");
  opt.wait = a.flag("wait");
  opt.executor = r.cfg.executor;
  opt.executor.type = a.text("executor", r.cfg.executor.type);
  if (opt.executor.type != "local" && opt.executor.type != "slurm")
    throw Error("--executor: unknown executor '" + opt.executor.type + "' (local, slurm)");
  opt.executor.jobs = static_cast<int>(a.integer("jobs", r.cfg.executor.jobs, 1, maxThreads()));
  opt.exe = besideSelf("bench-full");  // runs are `bench-full _cell SPEC` (itself, in bench-full)
  if (opt.exe.empty()) throw Error("cannot find the bench executable (/proc/self/exe)");
  return r;
}

bool isPlainDryRun(int argc, char** argv) {
  bool dry = false;
  for (int i = 2; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--fetch") return false;
    dry = dry || a == "--dry-run";
  }
  return dry;
}

int printDryRun(const RunConfig& cfg, const RunOptions& opt) {
  std::fputs(dryRunMatrix(cfg, opt).c_str(), stdout);
  return 0;
}

int cmdRunDry(int argc, char** argv) {
  if (printHelp(argc, argv, "run")) return 0;
  RunRequest r = readRunRequest(argc, argv);
  useSources(r.cfg, DataStore::fromEnvironment());
  return printDryRun(r.cfg, r.opt);
}

}  // namespace bench
