#include "src/cli/eval_flags.h"

#include <cstdlib>
#include <stdexcept>
#include <string>

#include "src/util/error.h"
#include "src/util/text.h"

namespace bench {

Args evalArgs(int argc, char** argv) {
  return Args(argc, argv, 2, {"json", "all-pairs", "kitti-segments", "pose-auc", "completeness"},
              {"gt",
               "est",
               "gt-format",
               "est-format",
               "gt-times",
               "est-times",
               "align",
               "n-to-align",
               "association",
               "max-diff",
               "delta",
               "delta-unit",
               "expected-frames",
               "run",
               "out",
               "align-rotation",
               "rotation-offset",
               "rel-tol",
               "robust",
               "robust-threshold",
               "time-offset",
               "offset-range",
               "lengths"});
}

bool evalOfARun(int argc, char** argv) {
  for (int i = 2; i < argc; ++i)
    if (std::string(argv[i]) == "--run") return true;
  return false;
}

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

}  // namespace bench
