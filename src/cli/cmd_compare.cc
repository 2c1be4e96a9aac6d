// bench compare BASELINE NEW: the regression gate (exit 1 on a regression).
#include <cmath>
#include <cstdio>
#include <cstring>

#include "src/cli/args.h"
#include "src/cli/commands.h"
#include "src/cli/help.h"
#include "src/report/compare.h"

namespace bench {

int cmdCompare(int argc, char** argv) {
  if (printHelp(argc, argv, "compare")) return 0;
  const Args a(argc, argv, 2, {}, {"tol-accuracy", "tol-time", "tol-registered"});
  if (a.positional().size() != 2) throw Error("usage: bench compare BASELINE NEW (bench compare --help)");
  auto percent = [&](const char* key, double fallback) {
    std::string v = a.text(key, "");
    if (v.empty()) return fallback;
    if (v.back() == '%') v.pop_back();
    double x;
    if (!parseDouble(v, x) || !std::isfinite(x) || x < 0) throw Error(std::string("--") + key + " takes a percentage, not '" + a.text(key, "") + "'");
    return x / 100.0;
  };
  CompareOptions o;
  o.tol_accuracy = percent("tol-accuracy", o.tol_accuracy);
  o.tol_time = percent("tol-time", o.tol_time);
  o.tol_registered = a.number("tol-registered", o.tol_registered);
  if (!(o.tol_registered >= 0 && o.tol_registered <= 1)) throw Error("--tol-registered takes a share of the frames, in [0, 1]");
  const CompareResult r = compareSummaries(loadSummary(a.positional()[0]), loadSummary(a.positional()[1]), o);
  std::fputs(compareMarkdown(r, o).c_str(), stdout);
  return r.regressions > 0 ? 1 : 0;
}

}  // namespace bench
