#include "src/io/metrics_json.h"

#include <cmath>
#include <cstdio>

namespace bench {

nlohmann::json statsToJson(const Stats& s) {
  return {{"n", s.n}, {"rmse", s.rmse}, {"mean", s.mean}, {"median", s.median}, {"std", s.std}, {"min", s.min}, {"max", s.max}, {"sse", s.sse}};
}

namespace {
// {"0.05": value, ...}: each figure under its threshold's name, so that a table column can name
// a threshold and find nothing (n/a) when a config chose other thresholds.
nlohmann::json byThreshold(const std::vector<double>& thresholds, const std::vector<double>& values) {
  nlohmann::json j = nlohmann::json::object();
  for (std::size_t k = 0; k < thresholds.size() && k < values.size(); ++k) {
    char name[32];
    std::snprintf(name, sizeof name, "%g", thresholds[k]);
    j[name] = values[k];
  }
  return j;
}
}  // namespace

nlohmann::json evalToJson(const EvalResult& r, const EvalOptions& o) {
  nlohmann::json j;
  j["association"] = {
      {"mode", toString(o.association)}, {"max_diff", o.max_diff}, {"gt_poses", r.gt_poses}, {"est_poses", r.est_poses}, {"matched", r.matched}};
  j["registered"] = {{"expected_frames", r.expected_frames}, {"matched_frames", r.registered_frames}, {"fraction", r.registered_fraction}};
  nlohmann::json R = nlohmann::json::array();
  for (int i = 0; i < 3; ++i) R.push_back({r.alignment.R(i, 0), r.alignment.R(i, 1), r.alignment.R(i, 2)});
  j["alignment"] = {{"type", toString(o.alignment)},
                    {"rotation_fit", toString(o.rotation_fit)},
                    {"n_to_align", o.n_to_align},
                    {"scale", r.alignment.s},
                    {"rotation", R},
                    {"translation", {r.alignment.t[0], r.alignment.t[1], r.alignment.t[2]}}};
  if (o.time_offset != EvalOptions::TimeOffset::None) {
    j["time_offset"] = {{"mode", o.time_offset == EvalOptions::TimeOffset::Estimate ? "estimate" : "given"}, {"offset_s", r.time_offset_s}};
    if (r.offset_search) {
      nlohmann::json curve = nlohmann::json::array();
      for (const auto& [off, e] : r.offset_search->curve) curve.push_back({off, e});
      j["time_offset"]["range_s"] = o.offset_range;
      j["time_offset"]["rmse_m"] = r.offset_search->rmse;
      j["time_offset"]["poses_in_span"] = r.offset_search->used;
      j["time_offset"]["curve"] = curve;
    }
  }
  if (o.alignment != Alignment::None) {
    nlohmann::json sup = {{"poses", r.support.poses}, {"dof", r.support.dof}, {"partial", !r.support.partial_reason.empty()}};
    if (r.support.rotation_sd_deg)
      sup["rotation_sd_deg"] = std::isfinite(*r.support.rotation_sd_deg) ? nlohmann::json(*r.support.rotation_sd_deg) : nlohmann::json("infinite");
    if (r.support.scale_dilution) sup["scale_dilution"] = *r.support.scale_dilution;
    if (!r.support.partial_reason.empty()) sup["reason"] = r.support.partial_reason;
    j["alignment"]["support"] = sup;
  }
  if (o.robust.method != RobustMethod::None)
    j["alignment"]["robust"] = {{"method", toString(o.robust.method)},
                                {"threshold_m", r.robust_threshold},
                                {"inliers", r.align_inliers},
                                {"points", r.align_points},
                                {"inlier_share", r.align_points ? static_cast<double>(r.align_inliers) / static_cast<double>(r.align_points) : 0.0}};
  if (r.collinear_axis)
    j["alignment"]["collinear_ground_truth"] = {{"axis", {(*r.collinear_axis)[0], (*r.collinear_axis)[1], (*r.collinear_axis)[2]}},
                                                {"turn_about_axis_deg", r.turn_about_axis_deg},
                                                {"note", "the ground truth lies on a line: the turn about it is fitted on the orientations"}};
  {
    const EvalResult::OrientationCheck& c = r.orientation;
    const Eigen::AngleAxisd aa(c.camera_offset);
    const Eigen::Vector4d q = quaternionFromRotation(c.camera_offset);
    j["rotation_offset"] = {{"mode", toString(o.rotation_offset)},
                            {"removed", c.removed},
                            {"camera_offset_deg", c.camera_offset_deg},
                            {"camera_offset_axis", {aa.axis()[0], aa.axis()[1], aa.axis()[2]}},
                            {"camera_offset_quaternion_xyzw", {q[0], q[1], q[2], q[3]}},
                            {"ape_rotation_mean_without_camera_offset_deg", c.mean_without_camera_offset_deg},
                            {"ape_rotation_mean_without_both_offsets_deg", c.mean_without_both_offsets_deg}};
    j["warnings"] = nlohmann::json::array();
    if (!r.rotation_warning.empty()) j["warnings"].push_back(r.rotation_warning);
    if (!r.offset_warning.empty()) j["warnings"].push_back(r.offset_warning);
    if (!r.support.rotation_warning.empty()) j["warnings"].push_back(r.support.rotation_warning);
  }
  j["ape"] = {{"translation_m", statsToJson(r.ape_translation)}, {"rotation_deg", statsToJson(r.ape_rotation_deg)}};
  if (r.ape_translation_inliers) j["ape"]["translation_m_inliers"] = statsToJson(*r.ape_translation_inliers);
  j["last_pose"] = {{"translation_m", r.last_translation},
                    {"rotation_deg", r.last_rotation_deg},
                    {"yaw_deg", r.last_yaw_deg},
                    {"pitch_deg", r.last_pitch_deg},
                    {"roll_deg", r.last_roll_deg}};
  j["pairwise"] = {{"translation_m", r.pairwise_translation},
                   {"rotation_deg", r.pairwise_rotation_deg},
                   {"yaw_deg", r.pairwise_yaw_deg},
                   {"pitch_deg", r.pairwise_pitch_deg},
                   {"roll_deg", r.pairwise_roll_deg}};
  nlohmann::json rpe = {{"delta", o.rpe.delta}, {"unit", toString(o.rpe.unit)}, {"all_pairs", o.rpe.all_pairs}, {"pairs", r.rpe_pairs}};
  if (r.rpe_translation) rpe["translation_m"] = statsToJson(*r.rpe_translation);
  if (r.rpe_rotation_deg) rpe["rotation_deg"] = statsToJson(*r.rpe_rotation_deg);
  j["rpe"] = rpe;
  if (o.alignment != Alignment::None)
    j["plausibility"] = {{"extent_m", r.extent_m},
                         {"diverged", !r.diverged_reason.empty()},
                         {"reason", r.diverged_reason},
                         {"partial", !r.support.partial_reason.empty()},
                         {"partial_reason", r.support.partial_reason}};
  if (!r.relative_lengths.empty()) {
    nlohmann::json lens = nlohmann::json::array();
    for (const auto& l : r.relative_lengths) {
      nlohmann::json e = {{"length_m", l.length}, {"pairs", l.pairs}};
      if (l.pairs) {
        e["translation_m"] = statsToJson(l.translation);
        e["translation_percent"] = statsToJson(l.translation_percent);
        e["rotation_deg"] = statsToJson(l.rotation_deg);
        e["yaw_deg"] = statsToJson(l.yaw_deg);
        const auto& bx = l.translation_percent_box;
        e["translation_percent_box"] = {bx[0], bx[1], bx[2], bx[3], bx[4]};
      }
      lens.push_back(e);
    }
    j["relative_lengths"] = lens;
    // One figure for the tables: the mean over the lengths that have pairs of their mean error in %
    // (as the KITTI devkit averages its lengths); absent when none has pairs.
    double sum = 0;
    int n = 0;
    for (const auto& l : r.relative_lengths)
      if (l.pairs) sum += l.translation_percent.mean, ++n;
    if (n) j["relative_lengths_mean_percent"] = sum / n;
  }
  if (r.complete) {
    j["completeness"] = {{"definition", "ETH3D SLAM benchmark: the estimate interpolated at every ground-truth frame, lost frames filled"},
                         {"frames", r.complete->frames},
                         {"filled_frames", r.complete->filled},
                         {"ate_rmse_m", r.complete->ate_rmse},
                         {"coverage_thresholds_m", o.coverage_thresholds_m},
                         {"coverage", r.coverage},
                         {"coverage_at", byThreshold(o.coverage_thresholds_m, r.coverage)}};
  }
  if (!r.completeness_left_out.empty()) j["completeness"] = {{"left_out", r.completeness_left_out}};
  if (r.pose_auc) {
    const PoseAuc& a = *r.pose_auc;
    j["pose_auc"] = {{"frames", a.frames},
                     {"registered", a.registered},
                     {"absolute",
                      {{"thresholds_m", a.abs_thresholds_m},
                       {"auc_percent", a.abs_auc},
                       {"recall_percent", a.abs_recall},
                       {"auc_at", byThreshold(a.abs_thresholds_m, a.abs_auc)}}}};
    if (a.pairs)
      j["pose_auc"]["relative"] = {{"pairs", a.pairs},
                                   {"thresholds_deg", a.rel_thresholds_deg},
                                   {"auc_percent", a.rel_auc},
                                   {"recall_percent", a.rel_recall},
                                   {"auc_at", byThreshold(a.rel_thresholds_deg, a.rel_auc)}};
    else
      j["pose_auc"]["relative"] = {
          {"left_out", "more than " + std::to_string(kMaxAucFrames) + " frames (or fewer than 2): the pairs are not counted"}};
  }
  if (r.kitti)
    j["kitti_segments"] = {{"segments", r.kitti->segments},
                           {"translation_percent", r.kitti->translation * 100.0},
                           {"rotation_deg_per_m", r.kitti->rotation * 180.0 / M_PI}};
  return j;
}

namespace {
void row(std::string& out, const char* name, const Stats& s) {
  char b[256];
  std::snprintf(b, sizeof b, "  %-22s %12.9f %12.9f %12.9f %12.9f %12.9f %12.9f\n", name, s.rmse, s.mean, s.median, s.std, s.min, s.max);
  out += b;
}
}  // namespace

std::string evalToText(const EvalResult& r, const EvalOptions& o) {
  std::string out;
  char b[512];
  std::snprintf(b, sizeof b, "association  %s, max_diff %g s: %zu matched of %zu estimated / %zu ground-truth poses\n", toString(o.association),
                o.max_diff, r.matched, r.est_poses, r.gt_poses);
  out += b;
  std::snprintf(b, sizeof b, "registered   %.4f (%zu of %zu expected frames)\n", r.registered_fraction, r.registered_frames, r.expected_frames);
  out += b;
  if (o.time_offset != EvalOptions::TimeOffset::None) {
    if (r.offset_search)
      std::snprintf(b, sizeof b,
                    "time offset  %+.6f s added to the estimate's stamps (estimated within ±%g s: aligned rmse %.6f m there, "
                    "against the ground truth interpolated)\n",
                    r.time_offset_s, o.offset_range, r.offset_search->rmse);
    else
      std::snprintf(b, sizeof b, "time offset  %+.6f s added to the estimate's stamps (given)\n", r.time_offset_s);
    out += b;
  }
  std::snprintf(b, sizeof b, "alignment    %s%s%s, scale %.10f\n", toString(o.alignment),
                o.rotation_fit == RotationFit::Orientations ? ", rotation fitted on the orientations" : "",
                o.n_to_align > 0 ? (" on the first " + std::to_string(o.n_to_align)).c_str() : "", r.alignment.s);
  out += b;
  if (o.robust.method != RobustMethod::None) {
    std::snprintf(b, sizeof b, "             %s: %zu of %zu poses within %.6g m (%.1f %%)\n", toString(o.robust.method), r.align_inliers,
                  r.align_points, r.robust_threshold, r.align_points ? 100.0 * r.align_inliers / r.align_points : 0.0);
    out += b;
  }
  if (r.collinear_axis) {
    std::snprintf(b, sizeof b, "             the ground truth lies on a line: the turn about it (%.4f deg) is fitted on the orientations\n",
                  r.turn_about_axis_deg);
    out += b;
  }
  std::snprintf(b, sizeof b,
                "rotation     constant camera-side offset %.4f deg (%s); mean APE rotation without it %.4f deg, "
                "without constant rotations on both sides %.4f deg\n",
                r.orientation.camera_offset_deg, r.orientation.removed ? "removed from the errors below" : "not removed",
                r.orientation.mean_without_camera_offset_deg, r.orientation.mean_without_both_offsets_deg);
  out += b;
  out += "\n  statistic                      rmse         mean       median          std          min          max\n";
  row(out, "APE translation (m)", r.ape_translation);
  row(out, "APE rotation (deg)", r.ape_rotation_deg);
  if (r.ape_translation_inliers) row(out, "APE transl. inliers (m)", *r.ape_translation_inliers);
  if (r.rpe_translation) {
    std::snprintf(b, sizeof b, "RPE delta %g %s%s (%zu pairs)", o.rpe.delta, toString(o.rpe.unit), o.rpe.all_pairs ? ", all pairs" : "", r.rpe_pairs);
    out += std::string("  ") + b + "\n";
    row(out, "RPE translation (m)", *r.rpe_translation);
    row(out, "RPE rotation (deg)", *r.rpe_rotation_deg);
  } else {
    out += "  RPE: no pairs at this delta\n";
  }
  for (const auto& l : r.relative_lengths) {
    if (!l.pairs) {
      std::snprintf(b, sizeof b, "  sub-trajectories of %g m: no pairs (the path is shorter)\n", l.length);
      out += b;
      continue;
    }
    std::snprintf(b, sizeof b,
                  "  sub-trajectories of %g m (%zu pairs): translation mean %.6f m (%.4f %%), rotation mean %.5f deg, yaw mean %.5f deg\n", l.length,
                  l.pairs, l.translation.mean, l.translation_percent.mean, l.rotation_deg.mean, l.yaw_deg.mean);
    out += b;
  }
  if (r.complete) {
    std::snprintf(b, sizeof b, "  complete (ETH3D): ATE rmse %.9f m over %zu frames, %zu of them lost and filled; within", r.complete->ate_rmse,
                  r.complete->frames, r.complete->filled);
    out += b;
    for (std::size_t k = 0; k < r.coverage.size(); ++k) {
      std::snprintf(b, sizeof b, " %g m: %.1f %%", o.coverage_thresholds_m[k], 100 * r.coverage[k]);
      out += b;
    }
    out += " of all frames\n";
  }
  if (!r.completeness_left_out.empty()) out += "  complete (ETH3D): left out: " + r.completeness_left_out + "\n";
  if (r.pose_auc) {
    const PoseAuc& a = *r.pose_auc;
    out += "  pose AUC (absolute, " + std::to_string(a.registered) + " of " + std::to_string(a.frames) + " frames):";
    for (std::size_t k = 0; k < a.abs_auc.size(); ++k) {
      std::snprintf(b, sizeof b, " @%g m %.2f %%", a.abs_thresholds_m[k], a.abs_auc[k]);
      out += b;
    }
    out += "\n";
    if (a.pairs) {
      out += "  pose AUC (relative, " + std::to_string(a.pairs) + " pairs):";
      for (std::size_t k = 0; k < a.rel_auc.size(); ++k) {
        std::snprintf(b, sizeof b, " @%g deg %.2f %%", a.rel_thresholds_deg[k], a.rel_auc[k]);
        out += b;
      }
      out += "\n";
    }
  }
  std::snprintf(b, sizeof b, "\nlast pose    translation %.7f m, rotation %.5f deg (yaw %.5f, pitch %.5f, roll %.5f)\n", r.last_translation,
                r.last_rotation_deg, r.last_yaw_deg, r.last_pitch_deg, r.last_roll_deg);
  out += b;
  std::snprintf(b, sizeof b, "pairwise     translation %.7f m, rotation %.5f deg (yaw %.5f, pitch %.5f, roll %.5f)\n", r.pairwise_translation,
                r.pairwise_rotation_deg, r.pairwise_yaw_deg, r.pairwise_pitch_deg, r.pairwise_roll_deg);
  out += b;
  if (!r.rotation_warning.empty()) out += "\nWARNING      " + r.rotation_warning + "\n";
  if (!r.offset_warning.empty()) out += "\nWARNING      " + r.offset_warning + "\n";
  if (!r.support.rotation_warning.empty()) out += "\nWARNING      " + r.support.rotation_warning + "\n";
  if (!r.diverged_reason.empty()) out += "\nDIVERGED     " + r.diverged_reason + " (the figures above are of a broken result)\n";
  if (!r.support.partial_reason.empty()) out += "\nPARTIAL      " + r.support.partial_reason + " (docs/metrics.md, \"Partial runs\")\n";
  if (r.kitti) {
    std::snprintf(b, sizeof b, "KITTI segments  %zu: translation %.4f %%, rotation %.6f deg/m\n", r.kitti->segments, r.kitti->translation * 100.0,
                  r.kitti->rotation * 180.0 / M_PI);
    out += b;
  }
  return out;
}

}  // namespace bench
