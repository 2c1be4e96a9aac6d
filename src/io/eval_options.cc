#include "src/io/eval_options.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "src/util/error.h"
#include "src/util/params.h"
#include "src/util/text.h"

namespace bench {
namespace {

using J = nlohmann::json;
using Bad = std::invalid_argument;
using O = EvalOptions;
using Table = OptionTable<O>;

// An option given by its name (an enum): Parse turns the text into the member (throwing its own
// message), Text the member back into the text.
template <class Parse, class Text>
void choiceRow(Table& t, std::string key, std::vector<std::string> choices, std::string doc, Parse parse, Text text) {
  const std::string range = joinNames(choices, " | "), name = key;
  t.custom(
      std::move(key), {"choice", "", range},
      [name, choices, parse](Params& p, const std::string& k, O& o) {
        const J& j = p.value(k);
        if (!j.is_string()) throw Bad(name + " must be one of " + joinNames(choices));
        parse(o, j.get<std::string>());
      },
      [text](const O& o) { return J(text(o)); }, std::move(doc));
}

double finiteNumber(const std::string& key, const J& j) {
  if (!j.is_number()) throw Bad(key + " must be a number");
  const double v = j.get<double>();
  if (!std::isfinite(v)) throw Bad(key + " must be a finite number");
  return v;
}

// Positive finite numbers: a sequence, or (from a flag) their text separated by commas.
std::vector<double> positiveList(const std::string& key, const J& j) {
  std::vector<double> out;
  auto add = [&](double v) {
    if (!(v > 0) || !std::isfinite(v)) throw Bad(key + " must be positive numbers, not " + optionNumberText(v));
    out.push_back(v);
  };
  if (j.is_number()) {
    add(j.get<double>());
  } else if (j.is_string()) {
    for (const std::string& f : splitFields(j.get<std::string>(), true)) {
      double v = 0;
      if (!parseDouble(f, v)) throw Bad(key + " must be positive numbers (e.g. 1,2,5), not '" + clip(f) + "'");
      add(v);
    }
  } else if (j.is_array()) {
    for (const J& x : j) add(finiteNumber(key, x));
  } else {
    throw Bad(key + " must be a list of positive numbers");
  }
  if (out.empty()) throw Bad(key + " must hold at least one number");
  return out;
}

void listRow(Table& t, const std::string& key, std::vector<double> O::*member, std::string unit, std::string doc) {
  t.custom(
      key, {"list", "", "> 0 each"}, [key, member](Params& p, const std::string& k, O& o) { o.*member = positiveList(key, p.value(k)); },
      [member](const O& o) { return J(o.*member); }, std::move(doc), std::move(unit));
}

Table makeTable() {
  Table t;
  choiceRow(
      t, "alignment", {"sim3", "se3", "none", "posyaw", "posyaw_scale"},
      "alignment of the estimate to the ground truth (posyaw: translation + turn about gravity, as rpg_trajectory_evaluation)",
      [](O& o, const std::string& s) { o.alignment = parseAlignment(s); }, [](const O& o) { return toString(o.alignment); });
  t.flag("align").alwaysWritten();
  choiceRow(
      t, "align_rotation", {"positions", "orientations"}, "fit the alignment's rotation on the positions (as evo) or on the orientations",
      [](O& o, const std::string& s) { o.rotation_fit = parseRotationFit(s); }, [](const O& o) { return toString(o.rotation_fit); });
  t.flag("align-rotation");
  choiceRow(
      t, "rotation_offset", {"none", "estimate"}, "remove a constant camera-side rotation before the errors (it is always estimated and reported)",
      [](O& o, const std::string& s) { o.rotation_offset = parseRotationOffset(s); }, [](const O& o) { return toString(o.rotation_offset); });
  t.flag("rotation-offset");
  choiceRow(
      t, "alignment_robust", {"none", "ransac", "huber"}, "an alignment gross errors cannot pull away",
      [](O& o, const std::string& s) { o.robust.method = parseRobustMethod(s); }, [](const O& o) { return toString(o.robust.method); });
  t.flag("robust");
  t.number(
       "robust_threshold", [](O& o) -> double& { return o.robust.threshold; }, 0, kInf, false,
       "the robust alignment's inlier threshold or Huber k (0: from the data)", "m")
      .flag("robust-threshold");
  t.custom(
       "time_offset", {"text", "", "none | estimate | seconds"},
       [](Params& p, const std::string& k, O& o) {
         const J& j = p.value(k);
         if (j.is_number()) {
           o.time_offset = EvalOptions::TimeOffset::Given;
           o.time_offset_s = finiteNumber("time_offset", j);
         } else if (j.is_string()) {
           parseTimeOffset(j.get<std::string>(), o);
         } else {
           throw Bad("time_offset must be none, estimate or a number of seconds");
         }
       },
       [](const O& o) { return J(timeOffsetText(o)); }, "seconds added to the estimate's stamps, or estimated within ± offset_range", "s")
      .flag("time-offset");
  t.number("offset_range", &O::offset_range, 0, kInf, true, "time_offset: estimate searches within ± this many seconds", "s").flag("offset-range");
  t.custom(
       "relative_lengths", {"list", "", "auto | > 0 each"},
       [](Params& p, const std::string& k, O& o) {
         const J& j = p.value(k);
         o.relative_lengths.clear();
         o.relative_lengths_auto = j.is_string() && j.get<std::string>() == "auto";
         if (!o.relative_lengths_auto) o.relative_lengths = positiveList("relative_lengths", j);
       },
       [](const O& o) { return o.relative_lengths_auto ? J("auto") : J(o.relative_lengths); },
       "relative errors over sub-trajectories of these lengths (auto: 10-50 % of the path, as rpg_trajectory_evaluation)", "m")
      .flag("lengths");
  t.boolean("pose_auc", &O::pose_auc, "also COLMAP's pose AUC, absolute and relative over all frame pairs").flag("pose-auc");
  listRow(t, "pose_auc_thresholds_m", &O::auc_thresholds_m, "m", "the absolute pose AUC's thresholds");
  t.flag("pose-auc-thresholds-m");
  listRow(t, "pose_auc_thresholds_deg", &O::auc_thresholds_deg, "deg", "the relative pose AUC's thresholds");
  t.flag("pose-auc-thresholds-deg");
  t.boolean("completeness", &O::completeness,
            "ETH3D's ATE with lost frames filled, and the share of all frames within coverage_thresholds_m: the scores that count lost frames "
            "(on by default; left out, with the reason, without stamps)")
      .flag("completeness");
  listRow(t, "coverage_thresholds_m", &O::coverage_thresholds_m, "m",
          "completeness: the share of all frames within each of these position errors (a lost frame is never within)");
  t.flag("coverage-thresholds-m");
  t.custom(
       "n_to_align", {"integer", "", "-1 | >= 1"},
       [](Params& p, const std::string& k, O& o) {
         const double v = finiteNumber("n_to_align", p.value(k));
         if (v != std::floor(v)) throw Bad("must be a whole number (-1: all, or a positive count), not " + optionNumberText(v));
         if (!(v == -1 || (v >= 1 && v <= 1e12))) throw Bad("n_to_align must be -1 (all) or a positive count, not " + optionNumberText(v));
         o.n_to_align = static_cast<long>(v);
       },
       [](const O& o) { return J(o.n_to_align); }, "align on the first N matched poses (-1: all)")
      .flag("n-to-align")
      .alwaysWritten();
  choiceRow(
      t, "association", {"evo", "tum", "index"}, "how estimated poses find their ground truth: by stamp (evo, or TUM's associate.py) or by index",
      [](O& o, const std::string& s) { o.association = parseAssociation(s); }, [](const O& o) { return toString(o.association); });
  t.flag("association").alwaysWritten();
  t.number("max_diff", &O::max_diff, 0, kInf, false, "association tolerance of the stamps", "s").flag("max-diff").alwaysWritten();
  t.boolean("kitti_segments", &O::kitti_segments, "also the KITTI devkit's segment metric (100..800 m)").flag("kitti-segments").alwaysWritten();
  t.number(
       "rpe.delta", [](O& o) -> double& { return o.rpe.delta; }, 0, kInf, true, "the relative pose error's step, in rpe.unit (whole in frames)")
      .flag("delta")
      .alwaysWritten();
  choiceRow(
      t, "rpe.unit", {"frames", "m"}, "the unit of rpe.delta", [](O& o, const std::string& s) { o.rpe.unit = parseDeltaUnit(s); },
      [](const O& o) { return toString(o.rpe.unit); });
  t.flag("delta-unit").alwaysWritten();
  t.boolean(
       "rpe.all_pairs", [](O& o) -> bool& { return o.rpe.all_pairs; }, "relative errors over all pairs instead of consecutive ones")
      .flag("all-pairs")
      .alwaysWritten();
  t.number(
       "rpe.rel_tol", [](O& o) -> double& { return o.rpe.rel_tol; }, 0, kInf, false,
       "metres and all pairs: keep the pairs within rel_tol x delta of the step")
      .flag("rel-tol")
      .alwaysWritten();
  return t;
}

}  // namespace

const OptionTable<EvalOptions>& evalOptionTable() {
  static const Table table = makeTable();
  return table;
}

EvalOptions readEvalOptions(Params& p) {
  p.allowKeys(evalOptionTable().blockKeys());
  EvalOptions o;
  evalOptionTable().read(p, o);
  try {
    o.validate();
  } catch (const std::invalid_argument& e) {
    p.failCheck(e);
  }
  return o;
}

J evalOptionsToJson(const EvalOptions& o) { return evalOptionTable().jsonOmittingDefaults(o); }

EvalOptions evalOptionsFromJson(const J& j) {
  Params p(j, "evaluation");
  return evalOptionTable().parsed(p);
}

J flagValue(const std::string& text) {
  long long i = 0;
  double v = 0;
  if (parseLong(text, i)) return J(i);
  if (parseDouble(text, v) && std::isfinite(v)) return J(v);
  return J(text);
}

std::vector<OptionInfo> describeEvalOptions() {
  std::vector<OptionInfo> out = evalOptionTable().describe(EvalOptions());
  for (OptionInfo& i : out)
    if (!i.flag.empty()) i.doc += " (bench eval --" + i.flag + ")";
  return out;
}

}  // namespace bench
