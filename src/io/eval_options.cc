#include "src/io/eval_options.h"

#include <cmath>
#include <algorithm>
#include <stdexcept>

#include "src/util/error.h"
#include "src/util/params.h"
#include "src/util/text.h"

namespace bench {
namespace {

using J = nlohmann::json;
using Bad = std::invalid_argument;

// An option given by its text: Parse turns the text into the member (throwing its own message),
// Text the member back into the text.
template <class Parse, class Text>
EvalOption choiceOption(std::string key, std::string flag, std::vector<std::string> choices, std::string doc, bool always, Parse parse, Text text) {
  EvalOption e{std::move(key), std::move(flag), "choice", joinNames(choices, " | "), "", std::move(doc), always, {}, {}};
  e.set = [key = e.key, choices, parse](EvalOptions& o, const J& j) {
    if (!j.is_string()) throw Bad(key + " must be one of " + joinNames(choices));
    parse(o, j.get<std::string>());
  };
  e.get = [text](const EvalOptions& o) { return J(text(o)); };
  return e;
}

double finiteNumber(const std::string& key, const J& j) {
  if (!j.is_number()) throw Bad(key + " must be a number");
  const double v = j.get<double>();
  if (!std::isfinite(v)) throw Bad(key + " must be a finite number");
  return v;
}

EvalOption numberOption(std::string key, std::string flag, std::function<double&(EvalOptions&)> ref, double lo, bool lo_open, std::string unit,
                        std::string doc, bool always = false) {
  EvalOption e{
      std::move(key), std::move(flag), "number", optionRangeText(lo, INFINITY, lo_open, false), std::move(unit), std::move(doc), always, {}, {}};
  e.set = [key = e.key, ref, lo, lo_open](EvalOptions& o, const J& j) {
    const double v = finiteNumber(key, j);
    if (v < lo || (lo_open && v == lo)) throw Bad(key + " must be " + optionRangePhrase(lo, INFINITY, lo_open) + ", not " + optionNumberText(v));
    ref(o) = v;
  };
  e.get = [ref](const EvalOptions& o) { return J(ref(const_cast<EvalOptions&>(o))); };
  return e;
}

EvalOption booleanOption(std::string key, std::string flag, std::function<bool&(EvalOptions&)> ref, std::string doc, bool always = false) {
  EvalOption e{std::move(key), std::move(flag), "boolean", "", "", std::move(doc), always, {}, {}};
  e.set = [key = e.key, ref](EvalOptions& o, const J& j) {
    if (!j.is_boolean()) throw Bad(key + " must be true or false");
    ref(o) = j.get<bool>();
  };
  e.get = [ref](const EvalOptions& o) { return J(ref(const_cast<EvalOptions&>(o))); };
  return e;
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

EvalOption listOption(std::string key, std::string flag, std::function<std::vector<double>&(EvalOptions&)> ref, std::string unit, std::string doc) {
  EvalOption e{std::move(key), std::move(flag), "list", "> 0 each", std::move(unit), std::move(doc), false, {}, {}};
  e.set = [key = e.key, ref](EvalOptions& o, const J& j) { ref(o) = positiveList(key, j); };
  e.get = [ref](const EvalOptions& o) { return J(ref(const_cast<EvalOptions&>(o))); };
  return e;
}

std::vector<EvalOption> makeTable() {
  std::vector<EvalOption> t;
  using O = EvalOptions;
  t.push_back(choiceOption(
      "alignment", "align", {"sim3", "se3", "none", "posyaw", "posyaw_scale"},
      "alignment of the estimate to the ground truth (posyaw: translation + turn about gravity, as rpg_trajectory_evaluation)", true,
      [](O& o, const std::string& s) { o.alignment = parseAlignment(s); }, [](const O& o) { return toString(o.alignment); }));
  t.push_back(choiceOption(
      "align_rotation", "align-rotation", {"positions", "orientations"},
      "fit the alignment's rotation on the positions (as evo) or on the orientations", false,
      [](O& o, const std::string& s) { o.rotation_fit = parseRotationFit(s); }, [](const O& o) { return toString(o.rotation_fit); }));
  t.push_back(choiceOption(
      "rotation_offset", "rotation-offset", {"none", "estimate"},
      "remove a constant camera-side rotation before the errors (it is always estimated and reported)", false,
      [](O& o, const std::string& s) { o.rotation_offset = parseRotationOffset(s); }, [](const O& o) { return toString(o.rotation_offset); }));
  t.push_back(choiceOption(
      "alignment_robust", "robust", {"none", "ransac", "huber"}, "an alignment gross errors cannot pull away", false,
      [](O& o, const std::string& s) { o.robust.method = parseRobustMethod(s); }, [](const O& o) { return toString(o.robust.method); }));
  t.push_back(numberOption(
      "robust_threshold", "robust-threshold", [](O& o) -> double& { return o.robust.threshold; }, 0, false, "m",
      "the robust alignment's inlier threshold or Huber k (0: from the data)"));
  {
    EvalOption e{"time_offset",
                 "time-offset",
                 "text",
                 "none | estimate | seconds",
                 "s",
                 "seconds added to the estimate's stamps, or estimated within ± offset_range",
                 false,
                 {},
                 {}};
    e.set = [](O& o, const J& j) {
      if (j.is_number()) {
        o.time_offset = EvalOptions::TimeOffset::Given;
        o.time_offset_s = finiteNumber("time_offset", j);
      } else if (j.is_string()) {
        parseTimeOffset(j.get<std::string>(), o);
      } else {
        throw Bad("time_offset must be none, estimate or a number of seconds");
      }
    };
    e.get = [](const O& o) { return J(timeOffsetText(o)); };
    t.push_back(std::move(e));
  }
  t.push_back(
      numberOption("offset_range", "offset-range", &O::offset_range, 0, true, "s", "time_offset: estimate searches within ± this many seconds"));
  {
    EvalOption e{"relative_lengths",
                 "lengths",
                 "list",
                 "auto | > 0 each",
                 "m",
                 "relative errors over sub-trajectories of these lengths (auto: 10-50 % of the path, as rpg_trajectory_evaluation)",
                 false,
                 {},
                 {}};
    e.set = [](O& o, const J& j) {
      o.relative_lengths.clear();
      o.relative_lengths_auto = j.is_string() && j.get<std::string>() == "auto";
      if (!o.relative_lengths_auto) o.relative_lengths = positiveList("relative_lengths", j);
    };
    e.get = [](const O& o) { return o.relative_lengths_auto ? J("auto") : J(o.relative_lengths); };
    t.push_back(std::move(e));
  }
  t.push_back(booleanOption("pose_auc", "pose-auc", &O::pose_auc, "also COLMAP's pose AUC, absolute and relative over all frame pairs"));
  t.push_back(listOption("pose_auc_thresholds_m", "pose-auc-thresholds-m", &O::auc_thresholds_m, "m", "the absolute pose AUC's thresholds"));
  t.push_back(listOption("pose_auc_thresholds_deg", "pose-auc-thresholds-deg", &O::auc_thresholds_deg, "deg", "the relative pose AUC's thresholds"));
  t.push_back(booleanOption(
      "completeness", "completeness", &O::completeness,
      "ETH3D's ATE with lost frames filled, and the share of all frames within coverage_thresholds_m: the scores that count lost frames (on by default; left out, with the reason, without stamps)"));
  t.push_back(listOption("coverage_thresholds_m", "coverage-thresholds-m", &O::coverage_thresholds_m, "m",
                         "completeness: the share of all frames within each of these position errors (a lost frame is never within)"));
  {
    EvalOption e{"n_to_align", "n-to-align", "integer", "-1 | >= 1", "", "align on the first N matched poses (-1: all)", true, {}, {}};
    e.set = [](O& o, const J& j) {
      const double v = finiteNumber("n_to_align", j);
      if (v != std::floor(v)) throw Bad("must be a whole number (-1: all, or a positive count), not " + optionNumberText(v));
      if (!(v == -1 || (v >= 1 && v <= 1e12))) throw Bad("n_to_align must be -1 (all) or a positive count, not " + optionNumberText(v));
      o.n_to_align = static_cast<long>(v);
    };
    e.get = [](const O& o) { return J(o.n_to_align); };
    t.push_back(std::move(e));
  }
  t.push_back(choiceOption(
      "association", "association", {"evo", "tum", "index"},
      "how estimated poses find their ground truth: by stamp (evo, or TUM's associate.py) or by index", true,
      [](O& o, const std::string& s) { o.association = parseAssociation(s); }, [](const O& o) { return toString(o.association); }));
  t.push_back(numberOption("max_diff", "max-diff", &O::max_diff, 0, false, "s", "association tolerance of the stamps", true));
  t.push_back(booleanOption("kitti_segments", "kitti-segments", &O::kitti_segments, "also the KITTI devkit's segment metric (100..800 m)", true));
  t.push_back(numberOption(
      "rpe.delta", "delta", [](O& o) -> double& { return o.rpe.delta; }, 0, true, "", "the relative pose error's step, in rpe.unit (whole in frames)",
      true));
  t.push_back(choiceOption(
      "rpe.unit", "delta-unit", {"frames", "m"}, "the unit of rpe.delta", true, [](O& o, const std::string& s) { o.rpe.unit = parseDeltaUnit(s); },
      [](const O& o) { return toString(o.rpe.unit); }));
  t.push_back(booleanOption(
      "rpe.all_pairs", "all-pairs", [](O& o) -> bool& { return o.rpe.all_pairs; }, "relative errors over all pairs instead of consecutive ones",
      true));
  t.push_back(numberOption(
      "rpe.rel_tol", "rel-tol", [](O& o) -> double& { return o.rpe.rel_tol; }, 0, false, "",
      "metres and all pairs: keep the pairs within rel_tol x delta of the step", true));
  return t;
}

// "rpe.delta" -> ("rpe", "delta"); "alignment" -> ("", "alignment").
std::pair<std::string, std::string> splitKey(const std::string& key) {
  const std::size_t dot = key.find('.');
  return dot == std::string::npos ? std::make_pair(std::string(), key) : std::make_pair(key.substr(0, dot), key.substr(dot + 1));
}

const J* lookup(const J& j, const std::string& key) {
  const auto [block, name] = splitKey(key);
  const J* b = &j;
  if (!block.empty()) {
    const auto it = j.find(block);
    if (it == j.end() || !it->is_object()) return nullptr;
    b = &*it;
  }
  const auto it = b->find(name);
  return it == b->end() ? nullptr : &*it;
}

}  // namespace

const std::vector<EvalOption>& evalOptionTable() {
  static const std::vector<EvalOption> table = makeTable();
  return table;
}

EvalOptions readEvalOptions(const J& block, const std::string& where, const std::map<std::string, std::string>& lines,
                            const std::map<std::string, std::string>& rpe_lines) {
  if (!block.is_object() && !block.is_null()) throw Error(where + ": must be a mapping of option: value");
  const J none = J::object();
  const J& rpe_block = block.is_object() && block.contains("rpe") && block["rpe"].is_object() ? block["rpe"] : none;
  const Params top(block, where, lines), rpe(rpe_block, where + ".rpe", rpe_lines);
  // Unknown keys first: a typo is named as such, not as a wrong value.
  std::vector<std::string> known_top, known_rpe;
  for (const EvalOption& e : evalOptionTable()) {
    const auto [b, name] = splitKey(e.key);
    (b.empty() ? known_top : known_rpe).push_back(name);
  }
  known_top.push_back("rpe");
  auto unknown = [](const J& j, const std::vector<std::string>& known, const Params& p) {
    if (!j.is_object()) p.fail("", "must be a mapping of key: value");
    for (auto it = j.begin(); it != j.end(); ++it)
      if (std::find(known.begin(), known.end(), it.key()) == known.end()) p.fail(it.key(), "unknown key (known: " + joinNames(known) + ")");
  };
  if (block.is_null()) return EvalOptions();
  unknown(block, known_top, top);
  if (block.contains("rpe")) {
    if (!block["rpe"].is_object()) top.fail("rpe", "must be a mapping of key: value (delta, unit, all_pairs, rel_tol)");
    unknown(block["rpe"], known_rpe, rpe);
  }
  EvalOptions o;
  for (const EvalOption& e : evalOptionTable()) {
    const J* v = lookup(block, e.key);
    if (!v) continue;
    const auto [b, name] = splitKey(e.key);
    try {
      e.set(o, *v);
    } catch (const std::invalid_argument& x) {
      (b.empty() ? top : rpe).fail(name, x.what());
    }
  }
  try {
    o.validate();
  } catch (const std::invalid_argument& x) {
    // The check names the option it is about: the longest key in its message.
    const std::string m = x.what();
    std::string best;
    for (const EvalOption& e : evalOptionTable())
      if (m.find(e.key) != std::string::npos && e.key.size() > best.size() && lookup(block, e.key)) best = e.key;
    const auto [b, name] = splitKey(best);
    (b.empty() ? top : rpe).fail(name, m);
  }
  return o;
}

J evalOptionsToJson(const EvalOptions& o) {
  const EvalOptions d;
  J j = J::object();
  for (const EvalOption& e : evalOptionTable()) {
    const J v = e.get(o);
    if (!e.always && v == e.get(d)) continue;
    const auto [b, name] = splitKey(e.key);
    (b.empty() ? j : j[b])[name] = v;
  }
  return j;
}

EvalOptions evalOptionsFromJson(const J& j) {
  EvalOptions o;
  for (const EvalOption& e : evalOptionTable())
    if (const J* v = lookup(j, e.key)) e.set(o, *v);
  return o;
}

J flagValue(const std::string& text) {
  long long i = 0;
  double v = 0;
  if (parseLong(text, i)) return J(i);
  if (parseDouble(text, v) && std::isfinite(v)) return J(v);
  return J(text);
}

std::string evalOptionDefault(const EvalOption& e) {
  const J v = e.get(EvalOptions());
  if (v.is_string()) return v.get<std::string>();
  if (v.is_number_float()) return optionNumberText(v.get<double>());
  if (!v.is_array()) return v.dump();
  std::string def;
  for (const J& x : v) def += (def.empty() ? "" : ", ") + optionNumberText(x.get<double>());
  return def.empty() ? "(none)" : def;
}

std::vector<OptionInfo> describeEvalOptions() {
  std::vector<OptionInfo> out;
  for (const EvalOption& e : evalOptionTable())
    out.push_back({e.key, e.type, evalOptionDefault(e), e.range, e.unit, e.doc + (e.flag.empty() ? "" : " (bench eval --" + e.flag + ")")});
  return out;
}

}  // namespace bench
