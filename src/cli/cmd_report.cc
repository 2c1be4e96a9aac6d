// bench report RESULTS [--format md|csv|latex|json] [--reference PIPELINE]
#include <cstdio>
#include <cstring>
#include <filesystem>

#include "src/cli/args.h"
#include "src/cli/commands.h"
#include "src/cli/help.h"
#include "src/io/atomic_file.h"
#include "src/report/compare.h"
#include "src/report/report.h"
#include "src/report/report_html.h"
#include "src/report/summary.h"
#include "src/util/subprocess.h"
#include "build_info.h"

namespace bench {

int cmdReport(int argc, char** argv) {
  if (printHelp(argc, argv, "report")) return 0;
  const Args a(argc, argv, 2, {}, {"format", "reference", "seed", "figures", "break-fraction", "registered-margin"});
  if (a.positional().size() != 1) throw Error("usage: bench report RESULTS_DIR (bench report --help)");
  ReportOptions o;
  o.format = parseReportFormat(a.text("format", "md"));
  o.model.reference = a.text("reference", "");
  o.model.seed = static_cast<std::uint64_t>(a.integer("seed", 1, 0, 4294967295LL));
  o.model.break_fraction = a.number("break-fraction", kDefaultBreakFraction);
  if (!(o.model.break_fraction >= 0 && o.model.break_fraction <= 1)) throw Error("--break-fraction must be a share of the frames, in [0, 1]");
  o.model.registered_margin = a.number("registered-margin", kDefaultRegisteredMargin);
  if (!(o.model.registered_margin >= 0 && o.model.registered_margin <= 1))
    throw Error("--registered-margin must be a share of the frames, in [0, 1]");
  const std::string dir = a.positional()[0];
  const nlohmann::json s = std::filesystem::is_directory(std::filesystem::path(dir) / "runs") ? collectSummary(dir) : loadSummary(dir);
  if (o.format == ReportFormat::Html) {
    if (!std::filesystem::is_directory(std::filesystem::path(dir) / "runs"))
      throw Error(dir + ": the HTML report needs the results folder (with runs/), not a summary file");
    // Links to the run files are absolute: the page is written wherever stdout goes.
    const std::string prefix = std::filesystem::absolute(dir).lexically_normal().string() + "/";
    std::fputs(htmlReportOf(dir, s, prefix, o.model).c_str(), stdout);
  } else {
    std::fputs(renderReport(s, o).c_str(), stdout);
  }
  if (a.has("figures")) {
    // The figures come from scripts/figures.py (Debian's python3-matplotlib).
    // The report model goes with it (robustness: the break levels are the model's, not redrawn).
    const std::string script = std::string(BENCH_SOURCE_DIR) + "/scripts/figures.py";
    const std::string out = a.text("figures", "");
    std::filesystem::create_directories(out);
    ReportOptions jo = o;
    jo.format = ReportFormat::Json;
    writeFileAtomic((std::filesystem::path(out) / "report.json").string(), renderReport(s, jo));
    const int rc = runCommand({"/usr/bin/python3", script, dir, out, (std::filesystem::path(out) / "report.json").string()}, out + ".log");
    std::fputs(tailOfFile(a.text("figures", "") + ".log", 5).c_str(), stderr);
    if (rc != 0) throw Error("figures failed (" + script + "), see " + a.text("figures", "") + ".log");
  }
  return 0;
}

}  // namespace bench
