// The model tracker's and the loss test's options, one row each (key, range, unit, doc), beside
// their structs (src/tracker/tracker_options.h), light; the tracker pipeline's table takes
// them whole, and each struct's validate() is its table's check plus the rules across options.
#include "src/tracker/tracker_options.h"

#include <optional>

#include "src/core/enum_names.h"
#include "src/util/error.h"
#include "src/util/option_table.h"

namespace bench {

namespace {
const EnumName<TrackMode> kModes[] = {{TrackMode::ModelOnly, "model-only"}, {TrackMode::VoOnly, "vo-only"}, {TrackMode::ModelVo, "model+vo"}};
}  // namespace

TrackMode parseTrackMode(const std::string& s) {
  if (const std::optional<TrackMode> m = enumValue(kModes, s)) return *m;
  throw Error("unknown tracking mode '" + s + "' (" + enumNamesText(kModes, ", ") + ")");
}

std::string toString(TrackMode m) { return enumName(kModes, m); }

const OptionTable<ModelTrackerOptions>& ModelTrackerOptions::table() {
  using T = ModelTrackerOptions;
  static const OptionTable<T> t =
      OptionTable<T>()
          .text("xml", &T::xml, "a ViSP tracker settings file, read after the options below")
          .integer("me_mask_size", &T::me_mask_size, 3, kNoMax, "moving edges: mask size", "px")
          .integer("me_mask_number", &T::me_mask_number, 1, kNoMax, "moving edges: mask orientations")
          .integer("me_range", &T::me_range, 1, kNoMax, "moving edges: search range along the normal", "px")
          .integer("me_sample_step", &T::me_sample_step, 1, kNoMax, "moving edges: sampling step along an edge", "px")
          .number("me_threshold", &T::me_threshold, 0, kInf, false, "moving edges: likelihood threshold")
          .integer("klt_max_features", &T::klt_max_features, 1, kNoMax, "KLT: points tracked")
          .integer("depth_step", &T::depth_step, 1, kNoMax, "dense depth: sampling step", "px")
          .number("near", &T::near, 0, kInf, true, "near clipping distance (below far)", "m")
          .number("far", &T::far, 0, kInf, true, "far clipping distance", "m")
          .boolean("fov_clipping", &T::fov_clipping, "clip the model to the field of view")
          .boolean("scanline", &T::scanline, "scan-line visibility of the model's faces")
          .number("angle_appear", &T::angle_appear_deg, 0, 90, true, "a face appears below this angle to the view (at most angle_disappear)", "deg")
          .number("angle_disappear", &T::angle_disappear_deg, 0, 90, true, "a face disappears beyond this angle to the view", "deg");
  return t;
}
const OptionTable<LossThresholds>& LossThresholds::table() {
  using L = LossThresholds;
  static const OptionTable<L> t =
      OptionTable<L>()
          .number("max_projection_error", &L::max_projection_error_deg, 0, 90, true, "the model is lost above this ViSP projection error", "deg")
          .integer("min_features", &L::min_features, 0, kNoMax, "the model is lost with fewer valid features")
          .number("max_residual", &L::max_residual, 0, kInf, false, "the model is lost above this rms residual of its pose (0: not checked)")
          .number("max_jump", &L::max_jump_m, 0, kInf, false, "the model is lost when its pose jumps farther from the odometry's (0: not checked)",
                  "m");
  return t;
}

void ModelTrackerOptions::validate() const {
  table().check(*this, "tracker: ");
  if (!edges && !klt && !depth) throw OptionError("features", "features: at least one of edge, klt, depth");
  if (!(far > near)) throw OptionError("far", "far must be beyond near (" + optionNumberText(near) + " m), not " + optionNumberText(far));
  if (angle_disappear_deg < angle_appear_deg) throw OptionError("angle_disappear", "angle_disappear must be at least angle_appear");
}

void LossThresholds::validate() const { table().check(*this, "tracker: "); }

std::string vispVersion() { return BENCH_VISP_VERSION; }

}  // namespace bench
