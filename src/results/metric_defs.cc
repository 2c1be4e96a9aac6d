#include "src/results/metric_defs.h"

namespace bench {

const std::vector<MetricDef>& summaryMetrics() {
  const bool hi = true;
  static const std::vector<MetricDef> m = {
      {"registered", "Registered fraction", "", "/eval/registered/fraction", 3, hi, Gate::Completeness},
      {"last_translation", "Last-pose translation error", "m", "/eval/last_pose/translation_m", 4, !hi, Gate::Accuracy},
      {"last_rotation", "Last-pose rotation error", "deg", "/eval/last_pose/rotation_deg", 3},
      {"last_yaw", "Last-pose yaw error", "deg", "/eval/last_pose/yaw_deg", 3},
      {"last_pitch", "Last-pose pitch error", "deg", "/eval/last_pose/pitch_deg", 3},
      {"last_roll", "Last-pose roll error", "deg", "/eval/last_pose/roll_deg", 3},
      {"pairwise_translation", "Pairwise translation error", "m", "/eval/pairwise/translation_m", 4, !hi, Gate::Accuracy},
      {"pairwise_rotation", "Pairwise rotation error", "deg", "/eval/pairwise/rotation_deg", 3},
      {"pairwise_yaw", "Pairwise yaw error", "deg", "/eval/pairwise/yaw_deg", 3},
      {"pairwise_pitch", "Pairwise pitch error", "deg", "/eval/pairwise/pitch_deg", 3},
      {"pairwise_roll", "Pairwise roll error", "deg", "/eval/pairwise/roll_deg", 3},
      {"ate_rmse", "ATE rmse", "m", "/eval/ape/translation_m/rmse", 4, !hi, Gate::Accuracy},
      {"rpe_translation", "RPE translation rmse", "m", "/eval/rpe/translation_m/rmse", 4, !hi, Gate::Accuracy},
      {"rpe_rotation", "RPE rotation rmse", "deg", "/eval/rpe/rotation_deg/rmse", 3, !hi, Gate::Accuracy},
      {"c2m_within_0.1", "C2M share within 0.1 m", "", "/c2m/within/0/share", 3, hi},
      {"c2m_within_0.5", "C2M share within 0.5 m", "", "/c2m/within/2/share", 3, hi},
      {"c2m_mean", "C2M mean distance", "m", "/c2m/mean_abs_m", 4, !hi, Gate::Accuracy},
      // Opt-in evaluation figures (docs/metrics.md): a column only where a run measured them.
      {"ate_inliers", "ATE rmse of the robust alignment's inliers", "m", "/eval/ape/translation_m_inliers/rmse", 4, !hi},
      {"time_offset", "Estimated time offset", "s", "/eval/time_offset/offset_s", 4},
      {"rpe_lengths", "Relative error over the sub-trajectory lengths", "%", "/eval/relative_lengths_mean_percent", 3, !hi},
      {"ate_complete", "ATE rmse, lost frames filled (ETH3D)", "m", "/eval/completeness/ate_rmse_m", 4, !hi, Gate::Accuracy},
      {"coverage_0.05", "Share of all frames within 5 cm", "", "/eval/completeness/coverage_at/0.05", 3, hi},
      {"pose_auc_5cm", "Pose AUC at 5 cm (absolute)", "%", "/eval/pose_auc/absolute/auc_at/0.05", 2, hi},
      {"pose_auc_5deg", "Pose AUC at 5 deg (relative)", "%", "/eval/pose_auc/relative/auc_at/5", 2, hi},
      {"wall_time", "Wall time", "s", "/timing/wall_s", 1, !hi, Gate::Time},
      {"peak_rss", "Peak memory", "MB", "/timing/peak_rss_mb", 0},
      // The model-aided tracker's own figures (runs of other pipelines do not have them).
      {"model_tracked", "Model-tracked fraction", "", "/extra/tracked_fraction", 3, hi, Gate::Accuracy},
      {"losses", "Model losses", "", "/extra/losses", 1},
      {"corrections", "Corrections by the model", "", "/extra/corrections", 1, hi},
      {"ms_per_frame", "Time per frame", "ms", "/extra/ms_per_frame", 1},
      {"model_ms_per_frame", "Model tracking per frame", "ms", "/extra/model_ms_per_frame", 1},
      {"vo_ms_per_frame", "Odometry per frame", "ms", "/extra/vo_ms_per_frame", 1},
  };
  return m;
}

const MetricDef* findMetric(const std::string& key) {
  for (const MetricDef& m : summaryMetrics())
    if (m.key == key) return &m;
  return nullptr;
}

const std::vector<std::string>& paperTableKeys() {
  static const std::vector<std::string> k = {"last_translation", "last_yaw", "last_pitch", "last_roll", "pairwise_translation", "pairwise_yaw",
                                             "pairwise_pitch", "pairwise_roll", "wall_time", "ate_rmse",
                                             // the score that counts lost frames, beside the ATE (docs/metrics.md, "Completeness")
                                             "ate_complete", "rpe_translation", "rpe_rotation", "registered", "coverage_0.05", "c2m_within_0.1",
                                             "c2m_mean", "model_tracked", "losses", "corrections", "ms_per_frame",
                                             // opt-in evaluation figures: a table only where a run has them
                                             "ate_inliers", "time_offset", "rpe_lengths", "pose_auc_5cm", "pose_auc_5deg"};
  return k;
}

const char* gateName(Gate g) {
  switch (g) {
    case Gate::Accuracy:
      return "accuracy";
    case Gate::Time:
      return "time";
    case Gate::Completeness:
      return "completeness";
    case Gate::None:
      break;
  }
  return "";
}

}  // namespace bench
