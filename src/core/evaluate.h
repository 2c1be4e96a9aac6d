#pragma once
// The evaluator: association, alignment, then every figure the harness reports. Numerics only.
#include <array>
#include <optional>
#include <string>

#include "src/core/alignment_support.h"
#include "src/core/completeness.h"
#include "src/core/metrics.h"
#include "src/core/pose_auc.h"
#include "src/core/robust_alignment.h"
#include "src/core/time_offset.h"
#include "src/core/stats.h"
#include "src/core/sync.h"

namespace bench {

// sim3, se3, none; posyaw: translation + turn about the ground truth's z (gravity) as
// rpg_trajectory_evaluation; posyaw_scale: the same with a scale (monocular-inertial).
enum class Alignment { Sim3, Se3, None, PosYaw, PosYawScale };
// What the alignment's rotation is fitted on: the positions (Umeyama, as evo does) or the
// orientations (W minimising the angles between gt_i and W est_i; scale and translation then
// from the positions). docs/metrics.md, "Rotation offsets".
enum class RotationFit { Positions, Orientations };
// A constant rotation on the camera side (gt_i ~ est_i X): always estimated and reported; with
// Estimate it is also removed before the errors are computed.
enum class RotationOffset { None, Estimate };

struct EvalOptions {
  Alignment alignment = Alignment::Sim3;
  RotationFit rotation_fit = RotationFit::Positions;
  RotationOffset rotation_offset = RotationOffset::None;
  // A robust position fit (alignment_robust, robust_threshold); with align_rotation: positions.
  RobustOptions robust;
  // The estimate's clock against the ground truth's (time_offset): none, a given number of
  // seconds added to the estimate's stamps, or estimated within ±offset_range (docs/metrics.md).
  enum class TimeOffset { None, Given, Estimate } time_offset = TimeOffset::None;
  double time_offset_s = 0;
  double offset_range = 0.5;
  long n_to_align = -1;  // -1: all matched poses
  AssociationMode association = AssociationMode::Evo;
  double max_diff = 0.01;  // seconds
  RpeOptions rpe;
  bool kitti_segments = false;
  // Relative errors over sub-trajectories of these lengths (metres; relative_lengths), or rpg's
  // default lengths (10-50 % of the path) with relative_lengths: auto. None by default.
  std::vector<double> relative_lengths;
  bool relative_lengths_auto = false;
  // COLMAP-style pose AUC (pose_auc): absolute, at these thresholds in metres, and relative over
  // all frame pairs, at these in degrees. Off by default.
  bool pose_auc = false;
  // Scores that do not reward losing track (completeness, on by default: the headline beside the
  // ATE): ETH3D's ATE with lost frames filled, and the share of all frames within
  // coverage_thresholds_m (docs/metrics.md). Left out, with the reason, without stamps.
  bool completeness = true;
  std::vector<double> coverage_thresholds_m = {0.01, 0.05, 0.1, 0.5};
  std::vector<double> auc_thresholds_m = defaultAbsThresholds();
  std::vector<double> auc_thresholds_deg = defaultRelThresholds();
  // Frames the pipeline was asked to estimate (frames with ground truth); 0: the number of
  // ground-truth poses.
  std::size_t expected_frames = 0;

  // Throws std::invalid_argument naming the offending option.
  void validate() const;
};

const char* toString(Alignment a);
const char* toString(AssociationMode m);
const char* toString(DeltaUnit u);
const char* toString(RotationFit f);
const char* toString(RotationOffset o);
RotationFit parseRotationFit(const std::string& s);        // positions | orientations
RotationOffset parseRotationOffset(const std::string& s);  // none | estimate
// "none", "estimate" or a number of seconds into o's time_offset fields; throws std::invalid_argument.
void parseTimeOffset(const std::string& s, EvalOptions& o);
std::string timeOffsetText(const EvalOptions& o);        // the inverse: none, estimate or the number
Alignment parseAlignment(const std::string& s);          // sim3 | se3 | none | posyaw | posyaw_scale
AssociationMode parseAssociation(const std::string& s);  // evo | tum | index
DeltaUnit parseDeltaUnit(const std::string& s);          // frames | m

struct EvalResult {
  // association
  std::size_t gt_poses = 0, est_poses = 0, matched = 0, expected_frames = 0;
  std::size_t registered_frames = 0;  // distinct ground-truth frames matched (<= expected_frames)
  double registered_fraction = 0;
  // alignment
  Sim3 alignment;
  // Set when the matched ground truth lies on a line (collinearAxis): the line's direction and the
  // turn about it fitted on the orientations, which the alignment includes.
  std::optional<Vec3> collinear_axis;
  // The offset added to the estimate's stamps before the association (0 without one), and the
  // search that found it (time_offset: estimate).
  double time_offset_s = 0;
  std::optional<OffsetSearch> offset_search;
  // Robust alignment: the points within the threshold (all of them without it), and the APE of
  // those (the plain APE below keeps every pose).
  std::size_t align_inliers = 0, align_points = 0;
  // How well the poses the alignment was fitted to determine it; a partial_reason marks the run
  // `partial` (docs/metrics.md, "Partial runs"): numbers kept, never the best of a table.
  AlignmentSupport support;
  double robust_threshold = 0;
  std::optional<Stats> ape_translation_inliers;
  double turn_about_axis_deg = 0;
  // Constant rotations found between the aligned orientations and the ground truth's (on every
  // matched pose): the camera-side X (gt_i ~ est_i X) and what the mean absolute rotation error
  // would be without it, and without the best constant rotations on both sides.
  struct OrientationCheck {
    Mat3 camera_offset = Mat3::Identity();
    double camera_offset_deg = 0;
    double mean_without_camera_offset_deg = 0;
    double mean_without_both_offsets_deg = 0;
    bool removed = false;  // rotation_offset: estimate: the errors below are after removing X
  } orientation;
  // Non-empty when the absolute rotation errors are large against the relative ones (see
  // kRotationWarning*): they then measure mostly something constant, not the error over time.
  std::string rotation_warning;
  // Non-empty when the estimated time offset lies at the edge of its search range (the true one
  // may be beyond it).
  std::string offset_warning;
  // absolute errors (after alignment); rotation figures in degrees
  Stats ape_translation, ape_rotation_deg;
  // last matched pose
  double last_translation = 0, last_rotation_deg = 0, last_yaw_deg = 0, last_pitch_deg = 0, last_roll_deg = 0;
  // pairwise error of the comparison paper: mean over matched poses
  double pairwise_translation = 0, pairwise_rotation_deg = 0, pairwise_yaw_deg = 0, pairwise_pitch_deg = 0, pairwise_roll_deg = 0;
  // relative errors
  std::size_t rpe_pairs = 0;
  std::optional<Stats> rpe_translation, rpe_rotation_deg;
  std::optional<SegmentErrors> kitti;
  struct LengthErrors {
    double length = 0;
    std::size_t pairs = 0;
    Stats translation, translation_percent, rotation_deg, yaw_deg;  // empty (n = 0) without pairs
    // The translation error in % as a box: min, first quartile, median, third quartile, max
    // (numpy's linear quantiles), for the box plots of the figures.
    std::array<double, 5> translation_percent_box{};
  };
  std::vector<LengthErrors> relative_lengths;
  std::optional<PoseAuc> pose_auc;
  std::optional<Completeness> complete;
  std::vector<double> coverage;       // per coverage threshold: share of the expected frames within it
  std::string completeness_left_out;  // why completeness was asked for and not computed
  // Plausibility (docs/metrics.md, "Diverged runs"): a result whose aligned trajectory is clearly
  // broken keeps its numbers but is marked. Only for aligned evaluations (sim3, se3).
  double extent_m = 0;          // diagonal of the matched ground truth's bounding box
  std::string diverged_reason;  // "" when plausible
  // per-pose series, for plots
  Trajectory gt_matched, est_aligned;
  PoseErrors per_pose;
};

// The rule that marks a result diverged, as numbers (docs/metrics.md).
constexpr double kDivergedAteShareOfExtent = 0.10;  // ATE rmse above 10 % of the trajectory's extent
constexpr double kDivergedRotationDeg = 30.0;       // APE rotation rmse above 30 degrees
constexpr double kDegenerateScale = 1e4;            // Sim(3) scale outside [1e-4, 1e4]
// The rotation warning: mean absolute rotation error at least 1 degree and at least 5 times the
// mean relative one.
constexpr double kRotationWarningMinDeg = 1.0;
constexpr double kRotationWarningRatio = 5.0;
constexpr double kDivergedC2MShareOfScene = 0.10;  // C2M median above 10 % of the mesh's extent

// The alignment's degrees of freedom (sim3 7, se3 6, posyaw 4, posyaw_scale 5, none 0).
int alignmentDof(Alignment a);

// Throws std::invalid_argument (empty trajectory, no overlap in time, too few matches, ...).
EvalResult evaluate(const Trajectory& gt, const Trajectory& est, const EvalOptions& opts);

}  // namespace bench
