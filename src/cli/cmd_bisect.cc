// bench bisect: the first commit at which a cell got worse beyond its noise (docs/history.md).
#include <cstdio>

#include "src/bisect/bisect.h"
#include "src/cli/args.h"
#include "src/cli/commands.h"
#include "src/cli/help.h"
#include "src/util/text.h"

namespace bench {

int cmdBisect(int argc, char** argv) {
  if (printHelp(argc, argv, "bisect")) return 0;
  const Args a(argc, argv, 2, {}, {"good", "bad", "config", "cell", "metric", "repeats", "build", "bench", "repo", "work", "tol-accuracy"});
  if (!a.positional().empty()) throw Error("bench bisect takes no positional arguments (bench bisect --help)");
  BisectOptions o;
  for (const char* k : {"good", "bad", "config", "cell"})
    if (!a.has(k)) throw Error(std::string("--") + k + " is required (bench bisect --help)");
  o.good = a.text("good", "");
  o.bad = a.text("bad", "");
  o.config = a.text("config", "");
  const std::string cell = a.text("cell", "");
  if (!splitCellName(cell, o.dataset, o.pipeline)) throw Error("--cell takes DATASET/PIPELINE, not '" + clip(cell) + "'");
  o.metric = a.text("metric", o.metric);
  o.repeats = static_cast<int>(a.integer("repeats", o.repeats, 1, 100));
  o.build = a.text("build", o.build);
  o.bench = a.text("bench", "");
  o.repo = a.text("repo", o.repo);
  o.work = a.text("work", "results/bisect-" + o.dataset + "-" + o.pipeline);
  std::string tol = a.text("tol-accuracy", "");
  if (!tol.empty()) {
    const bool percent = endsWith(tol, "%");
    if (percent) tol.pop_back();
    double v = 0;
    if (!parseDouble(tol, v) || !(v >= 0))
      throw Error("--tol-accuracy takes a share or a percentage, not '" + clip(a.text("tol-accuracy", "")) + "'");
    o.tolerance.tol = percent ? v / 100 : v;
  }
  const BisectResult r = bisect(o, [](const std::string& line) {
    std::fprintf(stderr, "%s\n", line.c_str());
    std::fflush(stderr);
  });
  std::fputs(bisectText(o, r).c_str(), stdout);
  return 0;
}

}  // namespace bench
