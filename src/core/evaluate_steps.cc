#include "src/core/evaluate_steps.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>

#include "src/core/orientation.h"

namespace bench::eval_steps {
namespace {
constexpr double kDeg = 180.0 / M_PI;

double mean(const std::vector<double>& v) {
  double s = 0;
  for (double x : v) s += x;
  return v.empty() ? 0.0 : s / static_cast<double>(v.size());
}
Stats scaled(Stats s, double f) {
  s.rmse *= f;
  s.mean *= f;
  s.median *= f;
  s.std *= f;
  s.min *= f;
  s.max *= f;
  s.sse *= f * f;
  return s;
}
void checkOrientations(const std::vector<Mat3>& est, const std::vector<Mat3>& gt, EvalResult::OrientationCheck& c) {
  c.camera_offset = cameraRotationOffset(est, gt);
  c.camera_offset_deg = rotationAngle(c.camera_offset) * kDeg;
  c.mean_without_camera_offset_deg = meanAngle(est, gt, Mat3::Identity(), c.camera_offset) * kDeg;
  const BothOffsets b = bothRotationOffsets(est, gt);
  c.mean_without_both_offsets_deg = meanAngle(est, gt, b.world, b.camera) * kDeg;
}
std::vector<Mat3> rotations(const Trajectory& t, long n) {
  std::vector<Mat3> out;
  out.reserve(static_cast<std::size_t>(n));
  for (long i = 0; i < n; ++i) out.push_back(t.poses[static_cast<std::size_t>(i)].block<3, 3>(0, 0));
  return out;
}
bool withScale(const EvalOptions& opts) { return opts.alignment == Alignment::Sim3 || opts.alignment == Alignment::PosYawScale; }
}  // namespace

Trajectory onGroundTruthClock(const Trajectory& gt, const Trajectory& est_given, const EvalOptions& opts, EvalResult& r) {
  if (opts.time_offset == EvalOptions::TimeOffset::None) return est_given;
  if (!gt.hasStamps() || !est_given.hasStamps()) throw std::invalid_argument("time_offset needs stamps on both trajectories");
  if (opts.time_offset == EvalOptions::TimeOffset::Estimate) {
    OffsetSearchOptions so;
    so.range = opts.offset_range;
    so.align = opts.alignment != Alignment::None;
    so.with_scale = withScale(opts);
    r.offset_search = estimateTimeOffset(gt, est_given, so);
    r.time_offset_s = r.offset_search->offset;
    if (std::abs(r.time_offset_s) >= 0.99 * opts.offset_range) {
      char b[256];
      std::snprintf(b, sizeof b,
                    "the estimated time offset (%+.4g s) is at the edge of its search range (±%g s): the true offset may lie "
                    "beyond it; widen offset_range",
                    r.time_offset_s, opts.offset_range);
      r.offset_warning = b;
    }
  } else {
    r.time_offset_s = opts.time_offset_s;
  }
  Trajectory shifted = est_given;
  for (double& t : shifted.stamps) t += r.time_offset_s;
  return shifted;
}

Association associateForEvaluation(const Trajectory& gt, const Trajectory& est, const EvalOptions& opts, EvalResult& r) {
  r.gt_poses = gt.size();
  r.est_poses = est.size();
  Association a = associate(gt, est, opts.association, opts.max_diff);
  r.matched = a.size();
  r.expected_frames = opts.expected_frames ? opts.expected_frames : gt.size();
  if (a.size() == 0) {
    if (opts.association == AssociationMode::Index) throw std::invalid_argument("nothing to associate");
    throw std::invalid_argument("no pose of the estimate is within max_diff of a ground-truth stamp (no overlap in time?)");
  }
  if (opts.alignment != Alignment::None && a.size() < 3)
    throw std::invalid_argument("only " + std::to_string(a.size()) + " matched poses: at least 3 are needed to align");
  // Registered frames: distinct ground-truth frames that an estimated pose found (evo's
  // association is not one-to-one: two poses of one frame register it once). More than were
  // asked for cannot be: an error, never a fraction clipped to 1.
  std::vector<std::size_t> frames(a.ref.begin(), a.ref.end());
  std::sort(frames.begin(), frames.end());
  const std::size_t distinct = static_cast<std::size_t>(std::unique(frames.begin(), frames.end()) - frames.begin());
  if (distinct > r.expected_frames)
    throw std::invalid_argument(std::to_string(distinct) + " ground-truth frames were matched but only " + std::to_string(r.expected_frames) +
                                " were expected (--expected-frames, or the run's frame count): the count cannot be");
  r.registered_frames = distinct;
  r.registered_fraction = static_cast<double>(distinct) / static_cast<double>(r.expected_frames);
  return a;
}

Aligned align(const Trajectory& gt_matched, Trajectory est_m, const EvalOptions& opts, EvalResult& r) {
  Aligned out;
  if (opts.alignment == Alignment::None) {
    out.est = std::move(est_m);
    return out;
  }
  const long all = static_cast<long>(gt_matched.size());
  const long n = opts.n_to_align < 0 ? all : std::min<long>(opts.n_to_align, all);
  if (n < 3) throw std::invalid_argument("n_to_align leaves fewer than 3 poses to align");
  const std::vector<Mat3> gt_r = rotations(gt_matched, n);
  const Eigen::Matrix3Xd x = est_m.positions().leftCols(n);
  const Eigen::Matrix3Xd y = gt_matched.positions().leftCols(n);
  const bool scale = opts.alignment == Alignment::Sim3 || opts.alignment == Alignment::PosYawScale;
  if (opts.alignment == Alignment::PosYaw || opts.alignment == Alignment::PosYawScale) {
    r.alignment = yawAlignment(x, y, scale);  // gravity is known: no turn about the collinear axis either
  } else if (opts.rotation_fit == RotationFit::Orientations) {
    // The rotation from the orientations (with the camera-side offset when it is removed: the
    // two are fitted together), scale and translation from the positions.
    const std::vector<Mat3> est_r = rotations(est_m, n);
    Mat3 world;
    if (opts.rotation_offset == RotationOffset::Estimate) {
      const BothOffsets b = bothRotationOffsets(est_r, gt_r);
      world = b.world;
      out.camera = b.camera;
    } else {
      world = worldRotationOffset(est_r, gt_r);
    }
    r.alignment = alignmentWithRotation(x, y, world, scale);
  } else {
    const RobustAlignment ra = robustAlignment(x, y, scale, opts.robust);
    r.alignment = ra.transform;
    r.align_points = static_cast<std::size_t>(n);
    r.align_inliers = ra.n_inliers;
    r.robust_threshold = ra.threshold;
    out.inliers = ra.inliers;
    // Ground truth on a line (a dolly, a rail, ViSP's Castle-simu): the positions leave the turn
    // about the line free, so it is fitted on the orientations instead of left to the noise.
    if (const std::optional<Vec3> axis = collinearAxis(y)) {
      std::vector<Mat3> est_r = rotations(est_m, n);
      for (Mat3& R : est_r) R = r.alignment.R * R;
      const double angle = rotationAboutAxis(est_r, gt_r, *axis);
      const Mat3 turn = axisRotation(*axis, angle);
      const Vec3 c = y.rowwise().mean();
      r.alignment.R = turn * r.alignment.R;
      r.alignment.t = turn * (r.alignment.t - c) + c;
      r.collinear_axis = *axis;
      r.turn_about_axis_deg = angle * kDeg;
    }
  }
  for (Pose& p : est_m.poses) p = r.alignment.apply(p);
  // How well the poses it was fitted to (the robust fit's inliers) determine it.
  std::vector<Eigen::Index> used;
  for (Eigen::Index i = 0; i < n; ++i)
    if (out.inliers.empty() || out.inliers[static_cast<std::size_t>(i)]) used.push_back(i);
  Eigen::Matrix3Xd fitted(3, static_cast<Eigen::Index>(used.size())), target(3, static_cast<Eigen::Index>(used.size()));
  for (std::size_t k = 0; k < used.size(); ++k) {
    fitted.col(static_cast<Eigen::Index>(k)) = r.alignment.apply(Vec3(x.col(used[k])));
    target.col(static_cast<Eigen::Index>(k)) = y.col(used[k]);
  }
  const RotationFrom from = opts.alignment == Alignment::PosYaw || opts.alignment == Alignment::PosYawScale ? RotationFrom::PositionsAboutZ
                            : opts.rotation_fit == RotationFit::Orientations                                ? RotationFrom::NotPositions
                                                                                                            : RotationFrom::Positions;
  r.support = alignmentSupport(fitted, target, alignmentDof(opts.alignment), scale, toString(opts.alignment), from, r.collinear_axis);
  out.est = std::move(est_m);
  return out;
}

void rotationOffsets(const Trajectory& gt_matched, Aligned& a, const EvalOptions& opts, EvalResult& r) {
  // What is constant in the orientation errors, on every matched pose (docs/metrics.md).
  const long all = static_cast<long>(gt_matched.size());
  const std::vector<Mat3> gt_r = rotations(gt_matched, all);
  const std::vector<Mat3> est_r = rotations(a.est, all);
  checkOrientations(est_r, gt_r, r.orientation);
  if (opts.rotation_offset != RotationOffset::Estimate) return;
  if (opts.alignment == Alignment::None || opts.rotation_fit == RotationFit::Positions) {
    a.camera = r.orientation.camera_offset;
  } else {  // fitted with the alignment's rotation: that is the one removed and reported
    r.orientation.camera_offset = a.camera;
    r.orientation.camera_offset_deg = rotationAngle(a.camera) * kDeg;
    r.orientation.mean_without_camera_offset_deg = meanAngle(est_r, gt_r, Mat3::Identity(), a.camera) * kDeg;
  }
  r.orientation.removed = true;
  for (Pose& p : a.est.poses) p.block<3, 3>(0, 0) = p.block<3, 3>(0, 0) * a.camera;
}

void absoluteErrors(const std::vector<bool>& align_inlier_mask, const EvalOptions& opts, EvalResult& r) {
  r.per_pose = absolutePoseErrors(r.gt_matched, r.est_aligned);
  const PoseErrors& e = r.per_pose;
  r.ape_translation = computeStats(e.translation);
  r.ape_rotation_deg = scaled(computeStats(e.rotation), kDeg);
  if (opts.robust.method != RobustMethod::None) {
    std::vector<double> in;
    for (std::size_t i = 0; i < align_inlier_mask.size(); ++i)
      if (align_inlier_mask[i]) in.push_back(e.translation[i]);
    if (!in.empty()) r.ape_translation_inliers = computeStats(in);
  }
  const std::size_t last = e.translation.size() - 1;
  r.last_translation = e.translation[last];
  r.last_rotation_deg = e.rotation[last] * kDeg;
  r.last_yaw_deg = e.yaw[last] * kDeg;
  r.last_pitch_deg = e.pitch[last] * kDeg;
  r.last_roll_deg = e.roll[last] * kDeg;
  r.pairwise_translation = r.ape_translation.mean;
  r.pairwise_rotation_deg = r.ape_rotation_deg.mean;
  r.pairwise_yaw_deg = mean(e.yaw) * kDeg;
  r.pairwise_pitch_deg = mean(e.pitch) * kDeg;
  r.pairwise_roll_deg = mean(e.roll) * kDeg;
}

void relativeErrors(const EvalOptions& opts, EvalResult& r) {
  const RelativeErrors rel = relativePoseErrors(r.gt_matched, r.est_aligned, opts.rpe);
  r.rpe_pairs = rel.pairs.size();
  if (!rel.pairs.empty()) {
    r.rpe_translation = computeStats(rel.translation);
    r.rpe_rotation_deg = scaled(computeStats(rel.rotation), kDeg);
  }
  if (r.rpe_rotation_deg && r.ape_rotation_deg.mean >= kRotationWarningMinDeg &&
      r.ape_rotation_deg.mean >= kRotationWarningRatio * r.rpe_rotation_deg->mean) {
    char b[1024];
    const std::string loose = !r.support.partial_reason.empty() ? r.support.partial_reason : r.support.rotation_warning;
    if (!loose.empty())  // not the estimate's: the alignment is free to turn
      std::snprintf(b, sizeof b,
                    "absolute rotation errors (mean %.3g deg) are %.0fx the relative ones (%.3g deg): the alignment is not determined by "
                    "the poses it was fitted to (%s), so they measure its freedom, not the estimate's orientation",
                    r.ape_rotation_deg.mean, r.ape_rotation_deg.mean / std::max(r.rpe_rotation_deg->mean, 1e-12), r.rpe_rotation_deg->mean,
                    loose.c_str());
    else
      std::snprintf(b, sizeof b,
                    "absolute rotation errors (mean %.3g deg) are %.0fx the relative ones (%.3g deg): they measure something slow or "
                    "constant, not the error from pose to pose; %.3g deg remain without a constant camera-side rotation (%.3g deg%s), "
                    "%.3g deg without constant rotations on both sides (docs/metrics.md, \"Rotation offsets\": align_rotation, rotation_offset)",
                    r.ape_rotation_deg.mean, r.ape_rotation_deg.mean / std::max(r.rpe_rotation_deg->mean, 1e-12), r.rpe_rotation_deg->mean,
                    r.orientation.mean_without_camera_offset_deg, r.orientation.camera_offset_deg, r.orientation.removed ? ", removed" : "",
                    r.orientation.mean_without_both_offsets_deg);
    r.rotation_warning = b;
    if (loose == r.support.rotation_warning) r.support.rotation_warning.clear();  // said once, in this warning
  }
}

void lengthErrors(const EvalOptions& opts, EvalResult& r) {
  const std::vector<double> lengths = opts.relative_lengths_auto ? defaultSubtrajectoryLengths(r.gt_matched) : opts.relative_lengths;
  for (double L : lengths) {
    const SubtrajectoryErrors se = subtrajectoryErrors(r.gt_matched, r.est_aligned, L);
    EvalResult::LengthErrors le;
    le.length = L;
    le.pairs = se.pairs;
    if (se.pairs) {
      le.translation = computeStats(se.translation);
      le.translation_percent = computeStats(se.translation_percent);
      le.rotation_deg = computeStats(se.rotation_deg);
      le.yaw_deg = computeStats(se.yaw_deg);
      const std::vector<double>& v = se.translation_percent;
      le.translation_percent_box = {percentile(v, 0), percentile(v, 25), percentile(v, 50), percentile(v, 75), percentile(v, 100)};
    }
    r.relative_lengths.push_back(le);
  }
}

void completeness(const Trajectory& gt, const Trajectory& est, const EvalOptions& opts, EvalResult& r) {
  if (!opts.completeness) return;
  if (!gt.hasStamps() || !est.hasStamps()) {
    r.completeness_left_out = "the ETH3D completeness interpolates the estimate in time: it needs stamps on both trajectories";
  } else if (opts.association == AssociationMode::Index) {
    r.completeness_left_out =
        "the ETH3D completeness interpolates the estimate in time: not with association: index (the stamps need not share a clock)";
  } else {
    // The ground truth of every frame asked for (not only the matched ones), the estimate filled.
    r.complete = eth3dCompleteness(gt, est, opts.alignment != Alignment::None, withScale(opts), opts.max_diff);
    const std::vector<double>& e = r.per_pose.translation;
    r.coverage = coverageAt(e, std::max(r.expected_frames, e.size()), opts.coverage_thresholds_m);
  }
}

void otherScores(const Trajectory& est, const Association& a, const EvalOptions& opts, EvalResult& r) {
  if (opts.pose_auc) r.pose_auc = poseAuc(r.gt_matched, r.est_aligned, r.expected_frames, opts.auc_thresholds_m, opts.auc_thresholds_deg);
  if (opts.kitti_segments) r.kitti = kittiSegmentErrors(r.gt_matched, est.subset(a.est));
}

void checkPlausibility(const Trajectory& gt, const Trajectory& est, const EvalOptions& opts, EvalResult& r) {
  // Values that overflow the arithmetic (coordinates near the double range) give inf/NaN figures:
  // an error, never a table of NaN.
  const bool finite = std::isfinite(r.alignment.s) && r.alignment.R.allFinite() && r.alignment.t.allFinite() &&
                      std::isfinite(r.ape_translation.rmse) && std::isfinite(r.ape_rotation_deg.rmse) && std::isfinite(r.last_translation) &&
                      std::isfinite(r.pairwise_translation) &&
                      (!r.rpe_translation || (std::isfinite(r.rpe_translation->rmse) && std::isfinite(r.rpe_rotation_deg->rmse)));
  if (!finite)
    throw std::invalid_argument(
        "the errors are not finite numbers: the trajectories' values are too large for the arithmetic "
        "(positions of " +
        std::to_string(gt.positions().cwiseAbs().maxCoeff()) + " / " + std::to_string(est.positions().cwiseAbs().maxCoeff()) +
        " in the ground truth / estimate)");
  if (opts.alignment == Alignment::None) return;
  const Eigen::Matrix3Xd g = r.gt_matched.positions();
  r.extent_m = (g.rowwise().maxCoeff() - g.rowwise().minCoeff()).norm();
  char b[256];
  if ((opts.alignment == Alignment::Sim3 || opts.alignment == Alignment::PosYawScale) &&
      (r.alignment.s < 1.0 / kDegenerateScale || r.alignment.s > kDegenerateScale)) {
    std::snprintf(b, sizeof b, "the Sim(3) scale %.3g is degenerate (outside [%.0e, %.0e])", r.alignment.s, 1.0 / kDegenerateScale, kDegenerateScale);
    r.diverged_reason = b;
  } else if (r.ape_translation.rmse > kDivergedAteShareOfExtent * r.extent_m) {
    std::snprintf(b, sizeof b, "ATE %.4g m is more than %.0f %% of the trajectory's extent (%.4g m)", r.ape_translation.rmse,
                  100 * kDivergedAteShareOfExtent, r.extent_m);
    r.diverged_reason = b;
  } else if (r.ape_rotation_deg.rmse > kDivergedRotationDeg) {
    std::snprintf(b, sizeof b, "the orientation error (rmse %.3g deg) is above %.0f deg", r.ape_rotation_deg.rmse, kDivergedRotationDeg);
    r.diverged_reason = b;
  }
}

}  // namespace bench::eval_steps
