#include <cstdio>
#include <cstring>
#include <cstdlib>

#include "src/cli/args.h"
#include "src/cli/commands.h"
#include "src/cli/help.h"
#include "src/cli/eval_flags.h"
#include "src/core/evaluate.h"
#include "src/io/atomic_file.h"
#include "src/io/evaluate_files.h"
#include "src/io/json_file.h"
#include "src/io/output_path.h"
#include "src/io/metrics_json.h"
#include "src/io/trajectory_io.h"
#include "src/util/text.h"

namespace bench {

int cmdEval(int argc, char** argv) {
  if (printHelp(argc, argv, "eval", {{"eval_flags", evalFlagsHelp()}})) return 0;
  const Args a = evalArgs(argc, argv);
  if (a.has("run")) throw Error("--run is evaluated by cmdEvalRun (the dispatcher routes it there)");
  if (!a.has("gt") || !a.has("est")) throw Error("--gt FILE and --est FILE are required (bench eval --help)");
  const FilesEvaluation e = evaluateFiles({a.text("gt", ""), a.text("gt-format", "auto"), a.text("gt-times", "")},
                                          {a.text("est", ""), a.text("est-format", "auto"), a.text("est-times", "")}, [&](EvalOptions& o) {
                                            applyEvalFlags(a, o);
                                            o.expected_frames = static_cast<std::size_t>(a.integer("expected-frames", 0, 0, 1000000000000LL));
                                          });
  for (const std::string& w : e.warnings) std::fprintf(stderr, "warning: %s\n", w.c_str());
  const EvalResult& r = e.result;
  const EvalOptions& o = e.options;
  if (a.flag("json"))
    std::printf("%s\n", evalToJson(r, o).dump(2).c_str());
  else
    std::fputs(evalToText(r, o).c_str(), stdout);
  return 0;
}

}  // namespace bench
