#include <cstdio>
#include <cstring>
#include <cstdlib>
#include <exception>
#include <thread>

#include "src/cli/args.h"
#include "src/cli/commands.h"
#include "src/cli/help.h"
#include "src/cli/eval_flags.h"
#include "src/core/evaluate.h"
#include "src/io/atomic_file.h"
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
  // The two files are read at the same time (long trajectories: parsing is a third of the time);
  // an error in the ground truth is reported before one in the estimate, as when read in turn.
  Trajectory gt, est;
  std::exception_ptr gt_error, est_error;
  std::thread gt_reader([&] {
    try {
      gt = readTrajectory(a.text("gt", ""), parseTrajectoryFormat(a.text("gt-format", "auto")), a.text("gt-times", ""));
    } catch (...) {
      gt_error = std::current_exception();
    }
  });
  try {
    est = readTrajectory(a.text("est", ""), parseTrajectoryFormat(a.text("est-format", "auto")), a.text("est-times", ""));
  } catch (...) {
    est_error = std::current_exception();
  }
  gt_reader.join();
  if (gt_error) std::rethrow_exception(gt_error);
  if (est_error) std::rethrow_exception(est_error);
  for (const auto* t : {&gt, &est}) {
    const std::size_t dup = countDuplicateStamps(*t);
    if (dup)
      std::fprintf(stderr, "warning: %s has %zu repeated timestamps (kept, as the reference evaluator does)\n",
                   (t == &gt ? a.text("gt", "") : a.text("est", "")).c_str(), dup);
  }
  EvalOptions o;
  // Without stamps on both sides, poses are matched by index.
  if (!(gt.hasStamps() && est.hasStamps())) o.association = AssociationMode::Index;
  applyEvalFlags(a, o);
  o.expected_frames = static_cast<std::size_t>(a.integer("expected-frames", 0, 0, 1000000000000LL));
  EvalResult r;
  try {
    r = evaluate(gt, est, o);
  } catch (const std::invalid_argument& e) {
    throw Error(std::string(e.what()) + " (ground truth " + a.text("gt", "") + ", estimate " + a.text("est", "") + ")");
  }
  if (a.flag("json"))
    std::printf("%s\n", evalToJson(r, o).dump(2).c_str());
  else
    std::fputs(evalToText(r, o).c_str(), stdout);
  return 0;
}

}  // namespace bench
