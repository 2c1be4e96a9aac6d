// bench eval --run RUN_DIR: a finished run re-evaluated with other options (bench-full: the
// run's dataset is read through its loader).
#include <cstdio>
#include <filesystem>

#include "datasets/loaders/registry.h"
#include "src/cli/commands.h"
#include "src/cli/eval_flags.h"
#include "src/io/atomic_file.h"
#include "src/io/json_file.h"
#include "src/io/output_path.h"
#include "src/runner/run_cell.h"
#include "src/util/text.h"

namespace bench {

int cmdEvalRun(int argc, char** argv) {
  if (wantsHelp(argc, argv)) return cmdEval(argc, argv);
  const Args a = evalArgs(argc, argv);
  const std::string dir = a.text("run", "");
  if (!std::filesystem::is_directory(dir))
    throw Error("--run " + dir + ": " + (std::filesystem::exists(dir) ? "not a folder" : "no such folder") +
                " (a run folder: RESULTS/NAME/runs/DATASET/PIPELINE/rep-K)");
  if (!std::filesystem::exists(std::filesystem::path(dir) / "spec.json"))
    throw Error("--run " + dir + ": not a run folder (it has no spec.json; a run folder is RESULTS/NAME/runs/DATASET/PIPELINE/rep-K)");
  CellSpec spec;
  try {
    spec = CellSpec::fromJson(readJsonFile(dir + "/spec.json"));
  } catch (const nlohmann::json::exception& e) {
    throw Error(dir + "/spec.json: not the spec of a run (" + jsonProblem(e) + ")");
  }
  const std::string out = a.text("out", "");
  if (!out.empty()) refuseInside(out, dir, "--out: a re-evaluation is not written into the run folder it re-evaluates");
  EvalOptions o = spec.eval;
  applyEvalFlags(a, o);
  const nlohmann::json j = evaluateRun(dir, spec.dataset, o, "");
  if (out.empty())
    std::printf("%s\n", jsonText(j).c_str());
  else
    writeJsonFile(out, j, 2);
  return 0;
}

}  // namespace bench
