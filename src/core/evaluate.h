#pragma once
// The evaluator: association, alignment, then every figure the harness reports. Numerics only.
#include <optional>
#include <string>

#include "src/core/metrics.h"
#include "src/core/stats.h"
#include "src/core/sync.h"

namespace bench {

enum class Alignment { Sim3, Se3, None };

struct EvalOptions {
  Alignment alignment = Alignment::Sim3;
  long n_to_align = -1;  // -1: all matched poses
  AssociationMode association = AssociationMode::Evo;
  double max_diff = 0.01;  // seconds
  RpeOptions rpe;
  bool kitti_segments = false;
  // Frames the pipeline was asked to estimate (frames with ground truth); 0: the number of
  // ground-truth poses.
  std::size_t expected_frames = 0;

  // Throws std::invalid_argument naming the offending option.
  void validate() const;
};

const char* toString(Alignment a);
const char* toString(AssociationMode m);
const char* toString(DeltaUnit u);
Alignment parseAlignment(const std::string& s);        // sim3 | se3 | none
AssociationMode parseAssociation(const std::string& s);  // evo | tum | index
DeltaUnit parseDeltaUnit(const std::string& s);        // frames | m

struct EvalResult {
  // association
  std::size_t gt_poses = 0, est_poses = 0, matched = 0, expected_frames = 0;
  double registered_fraction = 0;
  // alignment
  Sim3 alignment;
  // absolute errors (after alignment); rotation figures in degrees
  Stats ape_translation, ape_rotation_deg;
  // last matched pose
  double last_translation = 0, last_rotation_deg = 0, last_yaw_deg = 0, last_pitch_deg = 0, last_roll_deg = 0;
  // pairwise error of the comparison paper: mean over matched poses
  double pairwise_translation = 0, pairwise_rotation_deg = 0, pairwise_yaw_deg = 0, pairwise_pitch_deg = 0,
         pairwise_roll_deg = 0;
  // relative errors
  std::size_t rpe_pairs = 0;
  std::optional<Stats> rpe_translation, rpe_rotation_deg;
  std::optional<SegmentErrors> kitti;
  // per-pose series, for plots
  Trajectory gt_matched, est_aligned;
  PoseErrors per_pose;
};

// Throws std::invalid_argument (empty trajectory, no overlap in time, too few matches, ...).
EvalResult evaluate(const Trajectory& gt, const Trajectory& est, const EvalOptions& opts);

}  // namespace bench
