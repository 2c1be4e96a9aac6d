#include <cstdio>
#include <cstring>
#include <cstdlib>

#include "src/cli/args.h"
#include "src/cli/commands.h"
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
  if (wantsHelp(argc, argv)) {
    std::printf(
        "bench eval --gt FILE --est FILE [options]\n\n"
        "  --gt-format, --est-format auto|tum|kitti|euroc|colmap|nvm   (default auto)\n"
        "  --gt-times FILE, --est-times FILE   stamps for KITTI files (one per line)\n"
        "  --align sim3|se3|none|posyaw|posyaw_scale   (default sim3; posyaw: translation + yaw about z, as rpg)\n"
        "  --align-rotation positions|orientations\n"
        "                                      fit the alignment's rotation on positions (default, as evo) or orientations\n"
        "  --rotation-offset none|estimate     remove a constant camera-side rotation before the errors (default none;\n"
        "                                      it is always estimated and printed)\n"
        "  --n-to-align N                      align on the first N matched poses\n"
        "  --robust none|ransac|huber          an alignment gross errors cannot pull away (default none)\n"
        "  --robust-threshold M                its inlier threshold / Huber k in metres (default 0: from the data)\n"
        "  --time-offset none|estimate|S       seconds added to the estimate's stamps, or estimated (default none)\n"
        "  --offset-range S                    the estimate's search range, ± seconds (default 0.5)\n"
        "  --lengths auto|L1,L2,...            relative errors over sub-trajectories of these lengths in metres\n"
        "                                      (auto: 10-50 %% of the path, as rpg_trajectory_evaluation)\n"
        "  --association evo|tum|index         (default evo; index when a file has no stamps)\n"
        "  --max-diff S                        association tolerance in seconds (default 0.01)\n"
        "  --delta D --delta-unit frames|m     RPE step (default 1 frames)\n"
        "  --all-pairs                         RPE over all pairs instead of consecutive ones\n"
        "  --rel-tol F                         metres mode, all pairs: keep pairs within F x delta (default 0.1)\n"
        "  --kitti-segments                    also the KITTI devkit segment metric (100..800 m)\n"
        "  --pose-auc                          also COLMAP's pose AUC: absolute @ 2/5/20/50 cm, relative @ 1/2/5/10 deg\n"
        "  --completeness                      also ETH3D's ATE with lost frames filled, and the share of all frames\n"
        "                                      within 1/5/10/50 cm (a lost frame is never within)\n"
        "  --expected-frames N                 frames the pipeline was asked for (registered fraction)\n"
        "  --json                              print every figure as JSON (the keys of metrics.json)\n\n"
        "bench eval --run RUN_DIR [--align ...] [--out FILE.json] re-evaluates a finished run with other options\n"
        "against the ground truth kept in the run folder (the one it was made with), and prints the eval block\n"
        "of metrics.json, or writes it to FILE.json. The run folder itself is never changed.\n");
    return 0;
  }
  const Args a = evalArgs(argc, argv);
  if (a.has("run")) throw Error("--run is evaluated by cmdEvalRun (the dispatcher routes it there)");
  if (!a.has("gt") || !a.has("est")) throw Error("--gt FILE and --est FILE are required (bench eval --help)");
  const Trajectory gt = readTrajectory(a.text("gt", ""), parseTrajectoryFormat(a.text("gt-format", "auto")), a.text("gt-times", ""));
  const Trajectory est = readTrajectory(a.text("est", ""), parseTrajectoryFormat(a.text("est-format", "auto")), a.text("est-times", ""));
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
