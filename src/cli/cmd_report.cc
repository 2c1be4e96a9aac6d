// bench report RESULTS [--format md|csv|latex|json] [--reference PIPELINE]
#include <cstdio>
#include <cstring>
#include <filesystem>

#include "src/cli/args.h"
#include "src/cli/commands.h"
#include "src/report/compare.h"
#include "src/report/report.h"
#include "src/report/summary.h"

namespace bench {

int cmdReport(int argc, char** argv) {
  for (int i = 2; i < argc; ++i)
    if (!std::strcmp(argv[i], "--help")) {
      std::printf("bench report RESULTS_DIR [--format md|csv|latex|json] [--reference PIPELINE] [--seed N]\n\n"
                  "The comparison paper's tables (one per metric, datasets x pipelines, best per row marked), the relative\n"
                  "table against the reference pipeline with a mean row, and paired Wilcoxon tests on ATE.\n");
      return 0;
    }
  const Args a(argc, argv, 2, {}, {"format", "reference", "seed"});
  if (a.positional().size() != 1) throw Error("usage: bench report RESULTS_DIR (bench report --help)");
  ReportOptions o;
  o.format = parseReportFormat(a.text("format", "md"));
  o.reference = a.text("reference", "");
  o.seed = static_cast<std::uint64_t>(a.number("seed", 1));
  const std::string dir = a.positional()[0];
  const nlohmann::json s = std::filesystem::is_directory(std::filesystem::path(dir) / "runs") ? collectSummary(dir) : loadSummary(dir);
  std::fputs(renderReport(s, o).c_str(), stdout);
  return 0;
}

}  // namespace bench
