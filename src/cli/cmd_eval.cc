#include <cstdio>
#include <cstring>
#include <cstdlib>

#include "src/cli/args.h"
#include "src/cli/commands.h"
#include "src/core/evaluate.h"
#include "src/io/atomic_file.h"
#include "src/io/json_file.h"
#include "src/io/output_path.h"
#include "src/io/metrics_json.h"
#include "src/io/trajectory_io.h"
#include "datasets/loaders/registry.h"
#include "src/runner/run_cell.h"
#include "src/util/text.h"

namespace bench {
namespace {
// The evaluation flags over `o` (the defaults, or the options a run was made with).
void applyEvalFlags(const Args& a, EvalOptions& o) {
  try {
    if (a.has("align")) o.alignment = parseAlignment(a.text("align", ""));
    if (a.has("align-rotation")) o.rotation_fit = parseRotationFit(a.text("align-rotation", ""));
    if (a.has("rotation-offset")) o.rotation_offset = parseRotationOffset(a.text("rotation-offset", ""));
    if (a.has("robust")) o.robust.method = parseRobustMethod(a.text("robust", ""));
    if (a.has("time-offset")) parseTimeOffset(a.text("time-offset", ""), o);
    if (a.has("lengths")) {
      const std::string v = a.text("lengths", "");
      o.relative_lengths.clear();
      o.relative_lengths_auto = v == "auto";
      if (!o.relative_lengths_auto)
        for (const std::string& f : splitFields(v, true)) {
          char* end = nullptr;
          const double x = std::strtod(f.c_str(), &end);
          if (f.empty() || end != f.c_str() + f.size()) throw Error("--lengths: '" + f + "' is not a length in metres (auto, or e.g. 1,2,5)");
          o.relative_lengths.push_back(x);
        }
    }
    if (a.has("association")) o.association = parseAssociation(a.text("association", ""));
    if (a.has("delta-unit")) o.rpe.unit = parseDeltaUnit(a.text("delta-unit", ""));
  } catch (const std::invalid_argument& e) {
    throw Error(e.what());
  }
  o.n_to_align = static_cast<long>(a.integer("n-to-align", o.n_to_align, -1, 1000000000000LL));
  o.max_diff = a.number("max-diff", o.max_diff);
  o.rpe.delta = a.number("delta", o.rpe.delta);
  o.rpe.rel_tol = a.number("rel-tol", o.rpe.rel_tol);
  o.robust.threshold = a.number("robust-threshold", o.robust.threshold);
  o.offset_range = a.number("offset-range", o.offset_range);
  if (a.flag("all-pairs")) o.rpe.all_pairs = true;
  if (a.flag("kitti-segments")) o.kitti_segments = true;
  if (a.flag("pose-auc")) o.pose_auc = true;
  if (a.flag("completeness")) o.completeness = true;
}
}  // namespace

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
  const Args a(argc, argv, 2, {"json", "all-pairs", "kitti-segments", "pose-auc", "completeness"},
               {"gt", "est", "gt-format", "est-format", "gt-times", "est-times", "align", "n-to-align", "association", "max-diff",
                "delta", "delta-unit", "expected-frames", "run", "out", "align-rotation", "rotation-offset", "rel-tol", "robust", "robust-threshold", "time-offset", "offset-range", "lengths"});
  if (a.has("run")) {
    const std::string dir = a.text("run", "");
    CellSpec spec;
    try {
      spec = CellSpec::fromJson(readJsonFile(dir + "/spec.json"));
    } catch (const nlohmann::json::exception& e) {
      throw Error(dir + "/spec.json: not the spec of a run (" + clip(e.what()) + ")");
    }
    const std::string out = a.text("out", "");
    if (!out.empty()) refuseInside(out, dir, "--out: a re-evaluation is not written into the run folder it re-evaluates");
    EvalOptions o = spec.eval;
    applyEvalFlags(a, o);
    const nlohmann::json j = evaluateRun(dir, spec.dataset, o, "");
    if (out.empty()) std::printf("%s\n", j.dump(2).c_str());
    else writeFileAtomic(out, j.dump(2) + "\n");
    return 0;
  }
  if (!a.has("gt") || !a.has("est")) throw Error("--gt FILE and --est FILE are required (bench eval --help)");
  const Trajectory gt = readTrajectory(a.text("gt", ""), parseTrajectoryFormat(a.text("gt-format", "auto")), a.text("gt-times", ""));
  const Trajectory est = readTrajectory(a.text("est", ""), parseTrajectoryFormat(a.text("est-format", "auto")), a.text("est-times", ""));
  for (const auto* t : {&gt, &est}) {
    const std::size_t dup = countDuplicateStamps(*t);
    if (dup) std::fprintf(stderr, "warning: %s has %zu repeated timestamps (kept, as the reference evaluator does)\n",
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
  if (a.flag("json")) std::printf("%s\n", evalToJson(r, o).dump(2).c_str());
  else std::fputs(evalToText(r, o).c_str(), stdout);
  return 0;
}

}  // namespace bench
