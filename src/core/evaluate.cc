#include "src/core/evaluate.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <optional>
#include <stdexcept>

#include "src/core/enum_names.h"
#include "src/core/orientation.h"

namespace bench {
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
}  // namespace

void EvalOptions::validate() const {
  if (n_to_align == 0 || n_to_align < -1) throw std::invalid_argument("n_to_align must be -1 (all) or a positive count");
  if (association != AssociationMode::Index && !(max_diff > 0)) throw std::invalid_argument("max_diff must be a positive number of seconds");
  if (!(rpe.delta > 0)) throw std::invalid_argument("rpe.delta must be positive");
  if (rpe.unit == DeltaUnit::Frames && std::floor(rpe.delta) != rpe.delta) throw std::invalid_argument("rpe.delta in frames must be a whole number");
  if (!(rpe.rel_tol >= 0)) throw std::invalid_argument("rpe.rel_tol must be non-negative");
  for (const auto* list : {&auc_thresholds_m, &auc_thresholds_deg, &coverage_thresholds_m})
    for (double t : *list)
      if (!(t > 0) || !std::isfinite(t)) throw std::invalid_argument("pose AUC thresholds must be positive numbers");
  for (double L : relative_lengths)
    if (!(L > 0) || !std::isfinite(L)) throw std::invalid_argument("relative_lengths must be positive lengths in metres (or auto)");
  if (!std::isfinite(time_offset_s)) throw std::invalid_argument("time_offset must be a number of seconds, none or estimate");
  if (!(offset_range > 0) || !std::isfinite(offset_range)) throw std::invalid_argument("offset_range must be a positive number of seconds");
  if (!(robust.threshold >= 0) || !std::isfinite(robust.threshold))
    throw std::invalid_argument("robust_threshold must be a non-negative number of metres (0: from the data)");
  // Options that shape an alignment mean nothing without one: an error, not silently ignored.
  if (alignment == Alignment::None && robust.method != RobustMethod::None)
    throw std::invalid_argument("alignment_robust needs an alignment (sim3, se3, posyaw): with alignment none there is nothing to fit");
  if (alignment == Alignment::None && rotation_fit == RotationFit::Orientations)
    throw std::invalid_argument("align_rotation: orientations needs an alignment (sim3 or se3): with alignment none there is nothing to fit");
  if ((alignment == Alignment::PosYaw || alignment == Alignment::PosYawScale) &&
      (robust.method != RobustMethod::None || rotation_fit == RotationFit::Orientations))
    throw std::invalid_argument("posyaw fits a turn about gravity on the positions: not with alignment_robust or align_rotation: orientations");
  if (robust.method != RobustMethod::None && rotation_fit == RotationFit::Orientations)
    throw std::invalid_argument(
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
  opts.validate();
  if (gt.empty()) throw std::invalid_argument("the ground truth is empty");
  if (est_given.empty()) throw std::invalid_argument("the estimated trajectory is empty");
  EvalResult r;
  // The estimate on the ground truth's clock.
  Trajectory shifted;
  if (opts.time_offset != EvalOptions::TimeOffset::None) {
    if (!gt.hasStamps() || !est_given.hasStamps()) throw std::invalid_argument("time_offset needs stamps on both trajectories");
    if (opts.time_offset == EvalOptions::TimeOffset::Estimate) {
      OffsetSearchOptions so;
      so.range = opts.offset_range;
      so.align = opts.alignment != Alignment::None;
      so.with_scale = opts.alignment == Alignment::Sim3 || opts.alignment == Alignment::PosYawScale;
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
    shifted = est_given;
    for (double& t : shifted.stamps) t += r.time_offset_s;
  }
  const Trajectory& est = opts.time_offset != EvalOptions::TimeOffset::None ? shifted : est_given;
  r.gt_poses = gt.size();
  r.est_poses = est.size();
  const Association a = associate(gt, est, opts.association, opts.max_diff);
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
  {
    std::vector<std::size_t> frames(a.ref.begin(), a.ref.end());
    std::sort(frames.begin(), frames.end());
    const std::size_t distinct = static_cast<std::size_t>(std::unique(frames.begin(), frames.end()) - frames.begin());
    if (distinct > r.expected_frames)
      throw std::invalid_argument(std::to_string(distinct) + " ground-truth frames were matched but only " + std::to_string(r.expected_frames) +
                                  " were expected (--expected-frames, or the run's frame count): the count cannot be");
    r.registered_frames = distinct;
    r.registered_fraction = static_cast<double>(distinct) / static_cast<double>(r.expected_frames);
  }

  r.gt_matched = gt.subset(a.ref);
  Trajectory est_m = est.subset(a.est);

  const auto rotations = [](const Trajectory& t, long n) {
    std::vector<Mat3> out;
    out.reserve(static_cast<std::size_t>(n));
    for (long i = 0; i < n; ++i) out.push_back(t.poses[static_cast<std::size_t>(i)].block<3, 3>(0, 0));
    return out;
  };
  const long all = static_cast<long>(a.size());
  const std::vector<Mat3> gt_r = rotations(r.gt_matched, all);
  Mat3 camera = Mat3::Identity();       // the camera-side offset removed (rotation_offset: estimate)
  std::vector<bool> align_inlier_mask;  // robust alignment: per aligned pose
  if (opts.alignment != Alignment::None) {
    const long n = opts.n_to_align < 0 ? all : std::min<long>(opts.n_to_align, all);
    if (n < 3) throw std::invalid_argument("n_to_align leaves fewer than 3 poses to align");
    const Eigen::Matrix3Xd x = est_m.positions().leftCols(n);
    const Eigen::Matrix3Xd y = r.gt_matched.positions().leftCols(n);
    const bool scale = opts.alignment == Alignment::Sim3 || opts.alignment == Alignment::PosYawScale;
    if (opts.alignment == Alignment::PosYaw || opts.alignment == Alignment::PosYawScale) {
      r.alignment = yawAlignment(x, y, scale);  // gravity is known: no turn about the collinear axis either
    } else if (opts.rotation_fit == RotationFit::Orientations) {
      // The rotation from the orientations (with the camera-side offset when it is removed: the
      // two are fitted together), scale and translation from the positions.
      const std::vector<Mat3> est_r = rotations(est_m, n);
      const std::vector<Mat3> gt_n(gt_r.begin(), gt_r.begin() + n);
      Mat3 world;
      if (opts.rotation_offset == RotationOffset::Estimate) {
        const BothOffsets b = bothRotationOffsets(est_r, gt_n);
        world = b.world;
        camera = b.camera;
      } else {
        world = worldRotationOffset(est_r, gt_n);
      }
      r.alignment = alignmentWithRotation(x, y, world, scale);
    } else {
      const RobustAlignment ra = robustAlignment(x, y, scale, opts.robust);
      r.alignment = ra.transform;
      r.align_points = static_cast<std::size_t>(n);
      r.align_inliers = ra.n_inliers;
      r.robust_threshold = ra.threshold;
      align_inlier_mask = ra.inliers;
      // Ground truth on a line (a dolly, a rail, ViSP's Castle-simu): the positions leave the turn
      // about the line free, so it is fitted on the orientations instead of left to the noise.
      if (const std::optional<Vec3> axis = collinearAxis(y)) {
        std::vector<Mat3> est_r = rotations(est_m, n);
        for (Mat3& R : est_r) R = r.alignment.R * R;
        const double angle = rotationAboutAxis(est_r, std::vector<Mat3>(gt_r.begin(), gt_r.begin() + n), *axis);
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
      if (align_inlier_mask.empty() || align_inlier_mask[static_cast<std::size_t>(i)]) used.push_back(i);
    Eigen::Matrix3Xd fitted(3, static_cast<Eigen::Index>(used.size())), target(3, static_cast<Eigen::Index>(used.size()));
    for (std::size_t k = 0; k < used.size(); ++k) {
      fitted.col(static_cast<Eigen::Index>(k)) = r.alignment.apply(Vec3(x.col(used[k])));
      target.col(static_cast<Eigen::Index>(k)) = y.col(used[k]);
    }
    const RotationFrom from = opts.alignment == Alignment::PosYaw || opts.alignment == Alignment::PosYawScale ? RotationFrom::PositionsAboutZ
                              : opts.rotation_fit == RotationFit::Orientations                                ? RotationFrom::NotPositions
                                                                                                              : RotationFrom::Positions;
    r.support = alignmentSupport(fitted, target, alignmentDof(opts.alignment), scale, toString(opts.alignment), from, r.collinear_axis);
  }
  // What is constant in the orientation errors, on every matched pose (docs/metrics.md).
  {
    const std::vector<Mat3> est_r = rotations(est_m, all);
    checkOrientations(est_r, gt_r, r.orientation);
    if (opts.rotation_offset == RotationOffset::Estimate) {
      if (opts.alignment == Alignment::None || opts.rotation_fit == RotationFit::Positions) {
        camera = r.orientation.camera_offset;
      } else {  // fitted with the alignment's rotation: that is the one removed and reported
        r.orientation.camera_offset = camera;
        r.orientation.camera_offset_deg = rotationAngle(camera) * kDeg;
        r.orientation.mean_without_camera_offset_deg = meanAngle(est_r, gt_r, Mat3::Identity(), camera) * kDeg;
      }
      r.orientation.removed = true;
      for (Pose& p : est_m.poses) p.block<3, 3>(0, 0) = p.block<3, 3>(0, 0) * camera;
    }
  }
  r.est_aligned = std::move(est_m);  // what follows reads the aligned estimate from the result
  const Trajectory& aligned = r.est_aligned;

  r.per_pose = absolutePoseErrors(r.gt_matched, aligned);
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

  const RelativeErrors rel = relativePoseErrors(r.gt_matched, aligned, opts.rpe);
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
  {
    const std::vector<double> lengths = opts.relative_lengths_auto ? defaultSubtrajectoryLengths(r.gt_matched) : opts.relative_lengths;
    for (double L : lengths) {
      const SubtrajectoryErrors se = subtrajectoryErrors(r.gt_matched, aligned, L);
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
  if (opts.completeness && (!gt.hasStamps() || !est.hasStamps())) {
    r.completeness_left_out = "the ETH3D completeness interpolates the estimate in time: it needs stamps on both trajectories";
  } else if (opts.completeness && opts.association == AssociationMode::Index) {
    r.completeness_left_out =
        "the ETH3D completeness interpolates the estimate in time: not with association: index (the stamps need not share a clock)";
  } else if (opts.completeness) {
    // The ground truth of every frame asked for (not only the matched ones), the estimate filled.
    r.complete = eth3dCompleteness(gt, est, opts.alignment != Alignment::None,
                                   opts.alignment == Alignment::Sim3 || opts.alignment == Alignment::PosYawScale, opts.max_diff);
    r.coverage = coverageAt(e.translation, std::max(r.expected_frames, e.translation.size()), opts.coverage_thresholds_m);
  }
  if (opts.pose_auc) r.pose_auc = poseAuc(r.gt_matched, aligned, r.expected_frames, opts.auc_thresholds_m, opts.auc_thresholds_deg);
  if (opts.kitti_segments) r.kitti = kittiSegmentErrors(r.gt_matched, est.subset(a.est));
  // Values that overflow the arithmetic (coordinates near the double range) give inf/NaN figures:
  // an error, never a table of NaN.
  const bool finite = std::isfinite(r.alignment.s) && r.alignment.R.allFinite() && r.alignment.t.allFinite() &&
                      std::isfinite(r.ape_translation.rmse) && std::isfinite(r.ape_rotation_deg.rmse) && std::isfinite(r.last_translation) &&
                      std::isfinite(r.pairwise_translation) &&
                      (!r.rpe_translation || (std::isfinite(r.rpe_translation->rmse) && std::isfinite(r.rpe_rotation_deg->rmse)));
  if (finite && opts.alignment != Alignment::None) {
    const Eigen::Matrix3Xd g = r.gt_matched.positions();
    r.extent_m = (g.rowwise().maxCoeff() - g.rowwise().minCoeff()).norm();
    char b[256];
    if ((opts.alignment == Alignment::Sim3 || opts.alignment == Alignment::PosYawScale) &&
        (r.alignment.s < 1.0 / kDegenerateScale || r.alignment.s > kDegenerateScale)) {
      std::snprintf(b, sizeof b, "the Sim(3) scale %.3g is degenerate (outside [%.0e, %.0e])", r.alignment.s, 1.0 / kDegenerateScale,
                    kDegenerateScale);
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
  if (!finite)
    throw std::invalid_argument(
        "the errors are not finite numbers: the trajectories' values are too large for the arithmetic "
        "(positions of " +
        std::to_string(gt.positions().cwiseAbs().maxCoeff()) + " / " + std::to_string(est.positions().cwiseAbs().maxCoeff()) +
        " in the ground truth / estimate)");
  return r;
}

}  // namespace bench
