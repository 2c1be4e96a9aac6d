// bench: the command users call. The commands that need only the harness's own light libraries
// (evaluating trajectories, cloud-to-mesh distances, model conversion, the results database and
// history, what reads a results folder: summary, report, compare; the option tables: params; and
// planning a matrix: run --dry-run) run here, so they start
// in milliseconds and hold no memory for libraries they do not use; every other command (run,
// synth, data, features, ...) is handed, with its arguments unchanged, to bench-full in the same
// folder (exec: same process, same signals and exit code), which links the pipelines' libraries.
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <unistd.h>
#include <utility>

#include "src/cli/commands.h"
#include "src/cli/eval_flags.h"
#include "src/cli/run_command.h"
#include "src/cli/run_request.h"
#include "src/util/subprocess.h"

namespace {

// The light commands hold large arrays (a 200,000-pose pair is ~150 MB of poses, copies and
// errors; a C2M cloud more): on 4 KiB pages most of their time goes to page faults. glibc's
// malloc puts large allocations on transparent huge pages when its hugetlb tunable is set at
// start, so the command restarts itself once with it (scripts/bench-eval.sh measures the
// difference). `bench c2m` also gets a top_pad of 64 MiB: its heap then grows in steps that huge
// pages can back, not in the 128 KiB steps that fault in 4 KiB at a time (on the benchmark's
// city block: 15,000 page faults and 0.41 s of distances without it, 1,700 and 0.30 s with it;
// peak memory +13 MB); `bench eval` is slower with it (0.29-0.35 s against 0.32-0.39 s), so only
// c2m has it. A GLIBC_TUNABLES of the user's own is left alone; if the restart fails, the command
// runs as it is.
void restartOnHugePages(char** argv, const char* tunables) {
  const char* off = std::getenv("BENCH_NO_HUGE_PAGES");
  if (std::getenv("GLIBC_TUNABLES") || (off && *off && std::string(off) != "0")) return;
  if (::setenv("GLIBC_TUNABLES", tunables, 1) != 0) return;
  ::execv("/proc/self/exe", argv);
  ::unsetenv("GLIBC_TUNABLES");
}

}  // namespace

int main(int argc, char** argv) {
  if (argc >= 2) {
    const std::string cmd = argv[1];
    const std::pair<const char*, bench::CommandFunction> lean[] = {
        {"eval", bench::cmdEval},       {"c2m", bench::cmdC2M},       {"model", bench::cmdModel},     {"db", bench::cmdDb},
        {"history", bench::cmdHistory}, {"bisect", bench::cmdBisect}, {"summary", bench::cmdSummary}, {"report", bench::cmdReport},
        {"compare", bench::cmdCompare}, {"params", bench::cmdParams}};
    // A dry run plans the matrix without making a pipeline or reading a pixel; fetching is bench-full's.
    if (cmd == "run" && bench::isPlainDryRun(argc, argv)) return bench::runCommand("run", bench::cmdRunDry, argc, argv);
    for (const auto& [name, fn] : lean)
      if (cmd == name && !(cmd == "eval" && bench::evalOfARun(argc, argv))) {
        // Only the commands that hold large arrays (trajectories, clouds) restart on huge pages.
        if (cmd != "eval" && cmd != "c2m" && cmd != "model") return bench::runCommand(name, fn, argc, argv);
        restartOnHugePages(argv, cmd == "c2m" ? "glibc.malloc.hugetlb=1:glibc.malloc.top_pad=67108864" : "glibc.malloc.hugetlb=1");
        return bench::runCommand(name, fn, argc, argv);
      }
  }
  const std::string full = bench::besideSelf("bench-full");
  if (full.empty()) {
    std::fprintf(stderr, "bench: error: cannot find the bench executable (/proc/self/exe)\n");
    return 2;
  }
  ::execv(full.c_str(), argv);
  std::fprintf(stderr, "bench: error: cannot start %s (%s); it is built beside bench (cmake --build build)\n", full.c_str(), std::strerror(errno));
  return 2;
}
