// bench compare BASELINE NEW: the regression gate (exit 1 on a regression).
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>

#include "src/cli/args.h"
#include "src/cli/commands.h"
#include "src/cli/help.h"
#include "src/db/results_db.h"
#include "src/history/noise_gate.h"
#include "src/report/compare.h"

namespace bench {

int cmdCompare(int argc, char** argv) {
  if (printHelp(argc, argv, "compare")) return 0;
  const Args a(argc, argv, 2, {}, {"tol-accuracy", "tol-time", "tol-registered", "db"});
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
  const nlohmann::json current = loadSummary(a.positional()[1]);
  NoiseTable noise;
  if (a.has("db")) {
    HistoryOptions h;
    h.tol = o.tol_accuracy;
    h.abs_floor = o.abs_accuracy;
    h.time_tol = o.tol_time;
    h.time_floor = o.abs_time;
    std::string folder = a.positional()[1];
    if (!std::filesystem::is_directory(folder)) folder = std::filesystem::path(folder).parent_path().string();
    noise = noiseFromDatabase(*ResultsDb::openForReading(a.text("db", "")), folder, current, h);
    o.noise = &noise;
  }
  const CompareResult r = compareSummaries(loadSummary(a.positional()[0]), current, o);
  std::fputs(compareMarkdown(r, o).c_str(), stdout);
  return r.regressions > 0 ? 1 : 0;
}

}  // namespace bench
