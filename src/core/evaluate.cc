#include "src/core/evaluate.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "src/core/enum_names.h"
#include "src/core/evaluate_steps.h"
#include "src/util/option_error.h"

namespace bench {

// Each check throws OptionError naming the option it is about (the one that means nothing, when
// two options clash), so that a config's error points at that key's line.
void EvalOptions::validate() const {
  auto refuse = [](const char* key, const std::string& why) { throw OptionError(key, why); };
  if (n_to_align == 0 || n_to_align < -1) refuse("n_to_align", "n_to_align must be -1 (all) or a positive count");
  if (association != AssociationMode::Index && !(max_diff > 0)) refuse("max_diff", "max_diff must be a positive number of seconds");
  if (!(rpe.delta > 0)) refuse("rpe.delta", "rpe.delta must be positive");
  if (rpe.unit == DeltaUnit::Frames && std::floor(rpe.delta) != rpe.delta) refuse("rpe.delta", "rpe.delta in frames must be a whole number");
  if (!(rpe.rel_tol >= 0)) refuse("rpe.rel_tol", "rpe.rel_tol must be non-negative");
  for (const auto& [key, list] : {std::pair<const char*, const std::vector<double>*>{"pose_auc_thresholds_m", &auc_thresholds_m},
                                  {"pose_auc_thresholds_deg", &auc_thresholds_deg},
                                  {"coverage_thresholds_m", &coverage_thresholds_m}})
    for (double t : *list)
      if (!(t > 0) || !std::isfinite(t)) refuse(key, std::string(key) + " must be positive numbers");
  for (double L : relative_lengths)
    if (!(L > 0) || !std::isfinite(L)) refuse("relative_lengths", "relative_lengths must be positive lengths in metres (or auto)");
  if (!std::isfinite(time_offset_s)) refuse("time_offset", "time_offset must be a number of seconds, none or estimate");
  if (!(offset_range > 0) || !std::isfinite(offset_range)) refuse("offset_range", "offset_range must be a positive number of seconds");
  if (!(robust.threshold >= 0) || !std::isfinite(robust.threshold))
    refuse("robust_threshold", "robust_threshold must be a non-negative number of metres (0: from the data)");
  // Options that shape an alignment mean nothing without one: an error, not silently ignored.
  if (alignment == Alignment::None && robust.method != RobustMethod::None)
    refuse("alignment_robust", "alignment_robust needs an alignment (sim3, se3, posyaw): with alignment none there is nothing to fit");
  if (alignment == Alignment::None && rotation_fit == RotationFit::Orientations)
    refuse("align_rotation", "align_rotation: orientations needs an alignment (sim3 or se3): with alignment none there is nothing to fit");
  if ((alignment == Alignment::PosYaw || alignment == Alignment::PosYawScale) &&
      (robust.method != RobustMethod::None || rotation_fit == RotationFit::Orientations))
    refuse(robust.method != RobustMethod::None ? "alignment_robust" : "align_rotation",
           "posyaw fits a turn about gravity on the positions: not with alignment_robust or align_rotation: orientations");
  if (robust.method != RobustMethod::None && rotation_fit == RotationFit::Orientations)
    refuse("alignment_robust",
           "alignment_robust fits the rotation on positions: it cannot go with align_rotation: orientations "
           "(whose rotation is already a robust mean)");
}

namespace {
const EnumName<Alignment> kAlignments[] = {{Alignment::Sim3, "sim3"},
                                           {Alignment::Se3, "se3"},
                                           {Alignment::None, "none"},
                                           {Alignment::PosYaw, "posyaw"},
                                           {Alignment::PosYawScale, "posyaw_scale"}};
const EnumName<AssociationMode> kAssociations[] = {{AssociationMode::Evo, "evo"}, {AssociationMode::Tum, "tum"}, {AssociationMode::Index, "index"}};
const EnumName<RotationFit> kRotationFits[] = {{RotationFit::Positions, "positions"}, {RotationFit::Orientations, "orientations"}};
const EnumName<RotationOffset> kRotationOffsets[] = {{RotationOffset::None, "none"}, {RotationOffset::Estimate, "estimate"}};

}  // namespace

const char* toString(Alignment a) { return enumName(kAlignments, a); }
int alignmentDof(Alignment a) {
  switch (a) {
    case Alignment::Sim3:
      return 7;
    case Alignment::Se3:
      return 6;
    case Alignment::PosYaw:
      return 4;
    case Alignment::PosYawScale:
      return 5;
    case Alignment::None:
      break;
  }
  return 0;
}
const char* toString(AssociationMode m) { return enumName(kAssociations, m); }
const char* toString(DeltaUnit u) { return u == DeltaUnit::Frames ? "frames" : "m"; }
const char* toString(RotationFit f) { return enumName(kRotationFits, f); }
const char* toString(RotationOffset o) { return enumName(kRotationOffsets, o); }
void parseTimeOffset(const std::string& s, EvalOptions& o) {
  if (s == "none") {
    o.time_offset = EvalOptions::TimeOffset::None;
    o.time_offset_s = 0;
    return;
  }
  if (s == "estimate") {
    o.time_offset = EvalOptions::TimeOffset::Estimate;
    return;
  }
  char* end = nullptr;
  const double v = std::strtod(s.c_str(), &end);
  if (s.empty() || end != s.c_str() + s.size() || !std::isfinite(v))
    throw std::invalid_argument("time_offset must be none, estimate or a number of seconds, not '" + s + "'");
  o.time_offset = EvalOptions::TimeOffset::Given;
  o.time_offset_s = v;
}
std::string timeOffsetText(const EvalOptions& o) {
  if (o.time_offset == EvalOptions::TimeOffset::None) return "none";
  if (o.time_offset == EvalOptions::TimeOffset::Estimate) return "estimate";
  char b[64];
  std::snprintf(b, sizeof b, "%.17g", o.time_offset_s);
  return b;
}
RotationFit parseRotationFit(const std::string& s) { return parseEnum(kRotationFits, s, "align_rotation"); }
RotationOffset parseRotationOffset(const std::string& s) { return parseEnum(kRotationOffsets, s, "rotation_offset"); }
Alignment parseAlignment(const std::string& s) { return parseEnum(kAlignments, s, "alignment"); }
AssociationMode parseAssociation(const std::string& s) { return parseEnum(kAssociations, s, "association"); }
DeltaUnit parseDeltaUnit(const std::string& s) {
  if (s == "frames" || s == "f") return DeltaUnit::Frames;
  if (s == "m" || s == "meters" || s == "metres") return DeltaUnit::Meters;
  throw std::invalid_argument("rpe unit must be frames or m, not '" + s + "'");
}

EvalResult evaluate(const Trajectory& gt, const Trajectory& est_given, const EvalOptions& opts) {
  using namespace eval_steps;
  opts.validate();
  if (gt.empty()) throw std::invalid_argument("the ground truth is empty");
  if (est_given.empty()) throw std::invalid_argument("the estimated trajectory is empty");
  EvalResult r;
  const bool shift = opts.time_offset != EvalOptions::TimeOffset::None;
  const Trajectory shifted = shift ? onGroundTruthClock(gt, est_given, opts, r) : Trajectory();
  const Trajectory& est = shift ? shifted : est_given;
  const Association a = associateForEvaluation(gt, est, opts, r);
  r.gt_matched = gt.subset(a.ref);
  Aligned aligned = align(r.gt_matched, est.subset(a.est), opts, r);
  rotationOffsets(r.gt_matched, aligned, opts, r);
  r.est_aligned = std::move(aligned.est);
  absoluteErrors(aligned.inliers, opts, r);
  relativeErrors(opts, r);
  lengthErrors(opts, r);
  completeness(gt, est, opts, r);
  otherScores(est, a, opts, r);
  checkPlausibility(gt, est, opts, r);
  return r;
}

}  // namespace bench
