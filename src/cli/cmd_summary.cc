#include <cstdio>
#include <filesystem>

#include "src/cli/args.h"
#include "src/cli/commands.h"
#include "src/cli/help.h"
#include "src/report/summary.h"
#include "src/io/folder_lock.h"

namespace bench {

int cmdSummary(int argc, char** argv) {
  if (printHelp(argc, argv, "summary")) return 0;
  const Args a(argc, argv, 2, {}, {});
  if (a.positional().size() != 1) throw Error("usage: bench summary RESULTS_DIR");
  const std::string dir = a.positional()[0];
  if (!std::filesystem::is_directory(std::filesystem::path(dir) / "runs")) throw Error(dir + ": not a results folder (no runs/)");
  const FolderLock lock(dir, "bench summary", false);
  const nlohmann::json s = writeSummary(dir);
  std::fputs(summaryMarkdown(s).c_str(), stdout);
  return 0;
}

}  // namespace bench
