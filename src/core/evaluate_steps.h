#pragma once
// The steps of evaluate() (src/core/evaluate.h), in the order it takes them, each a function a
// test can call on its own: the clock, the association, the alignment, the orientation offsets,
// the figures (absolute, relative, over lengths, completeness and the rest) and the plausibility
// check. Each reads what the steps before it left in the EvalResult and adds its own part.
// Numerics only; every step throws std::invalid_argument for what cannot be evaluated.
#include <vector>

#include "src/core/evaluate.h"

namespace bench::eval_steps {

// 1. Clock: the estimate on the ground truth's clock (time_offset: none, a given offset, or one
// searched for; r.time_offset_s, r.offset_search, r.offset_warning).
Trajectory onGroundTruthClock(const Trajectory& gt, const Trajectory& est, const EvalOptions& o, EvalResult& r);

// 2. Association: which estimated pose goes with which ground-truth pose; the counts (gt_poses,
// est_poses, matched, expected_frames) and the registered frames (distinct ground-truth frames
// found, never more than expected).
Association associateForEvaluation(const Trajectory& gt, const Trajectory& est, const EvalOptions& o, EvalResult& r);

// 3. Alignment: r.alignment fitted on the first n_to_align matched poses (Umeyama, a yaw-only
// fit, on the orientations, or robust; the turn about a collinear ground truth) and how well
// those poses determine it (r.support). `est` is the matched estimate; it comes back aligned.
struct Aligned {
  Trajectory est;                  // the matched estimate, aligned
  Mat3 camera = Mat3::Identity();  // the camera-side offset fitted with the rotation (rotation_offset: estimate)
  std::vector<bool> inliers;       // the robust fit's, per aligned pose; empty without one
};
Aligned align(const Trajectory& gt_matched, Trajectory est, const EvalOptions& o, EvalResult& r);

// 4. Orientation offsets: what is constant in the orientation errors (r.orientation), removed
// from the aligned estimate with rotation_offset: estimate.
void rotationOffsets(const Trajectory& gt_matched, Aligned& a, const EvalOptions& o, EvalResult& r);

// 5. Figures, from r.gt_matched and r.est_aligned: the absolute errors with the last-pose and
// pairwise ones of the comparison paper; the relative ones (and the rotation warning); over
// path lengths; completeness and coverage (they need the whole ground truth and estimate), the
// pose AUC and KITTI's segments (on the unaligned matched estimate: `est` on the ground truth's
// clock and its association).
void absoluteErrors(const std::vector<bool>& inliers, const EvalOptions& o, EvalResult& r);
void relativeErrors(const EvalOptions& o, EvalResult& r);
void lengthErrors(const EvalOptions& o, EvalResult& r);
void completeness(const Trajectory& gt, const Trajectory& est, const EvalOptions& o, EvalResult& r);
void otherScores(const Trajectory& est, const Association& a, const EvalOptions& o, EvalResult& r);

// 6. Plausibility: figures that are not finite are an error; an aligned result that is clearly
// broken (a degenerate scale, ATE above 10 % of the extent, orientations off by 30 deg) keeps its
// numbers and gets r.diverged_reason.
void checkPlausibility(const Trajectory& gt, const Trajectory& est, const EvalOptions& o, EvalResult& r);

}  // namespace bench::eval_steps
