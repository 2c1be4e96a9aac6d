// The evaluator's steps one by one (src/core/evaluate_steps.h): clock, association, alignment,
// orientation offsets, figures and plausibility, each on trajectories built so its answer is known.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "src/core/evaluate_steps.h"
#include "src/core/geometry.h"
#include "tests/random_walk.h"

namespace bench {
namespace {
using namespace eval_steps;

Sim3 someSimilarity() {
  Sim3 S;
  S.R = Eigen::AngleAxisd(0.7, Vec3(1, 2, 3).normalized()).toRotationMatrix();
  S.t = Vec3(4, -2, 1);
  S.s = 2.5;
  return S;
}
// The ground truth seen in another frame (est = S^-1 gt): aligning it back must find S.
Trajectory inverseOf(const Trajectory& gt, const Sim3& S) {
  Sim3 inv;
  inv.s = 1 / S.s;
  inv.R = S.R.transpose();
  inv.t = -(inv.R * S.t) / S.s;
  Trajectory est = gt;
  for (Pose& p : est.poses) p = inv.apply(p);
  return est;
}

TEST(EvaluateSteps, ClockAddsAGivenOffsetToTheEstimatesStamps) {
  const Trajectory gt = randomWalk(20, 1);
  EvalOptions o;
  o.time_offset = EvalOptions::TimeOffset::Given;
  o.time_offset_s = 0.25;
  EvalResult r;
  const Trajectory shifted = onGroundTruthClock(gt, gt, o, r);
  EXPECT_DOUBLE_EQ(r.time_offset_s, 0.25);
  for (std::size_t i = 0; i < gt.size(); ++i) EXPECT_DOUBLE_EQ(shifted.stamps[i], gt.stamps[i] + 0.25);
  Trajectory unstamped = gt;
  unstamped.stamps.clear();
  EXPECT_THROW(onGroundTruthClock(gt, unstamped, o, r), std::invalid_argument);
}

TEST(EvaluateSteps, ClockFindsAnOffsetAndWarnsAtTheEdgeOfItsRange) {
  const Trajectory gt = randomWalk(200, 2);
  Trajectory late = gt;
  for (double& t : late.stamps) t -= 0.3;  // the estimate's clock is 0.3 s behind
  EvalOptions o;
  o.time_offset = EvalOptions::TimeOffset::Estimate;
  o.offset_range = 0.5;
  EvalResult r;
  onGroundTruthClock(gt, late, o, r);
  EXPECT_NEAR(r.time_offset_s, 0.3, 0.011);
  EXPECT_TRUE(r.offset_warning.empty()) << r.offset_warning;
  o.offset_range = 0.3;  // the true offset on the edge
  EvalResult edge;
  onGroundTruthClock(gt, late, o, edge);
  EXPECT_NE(edge.offset_warning.find("edge of its search range"), std::string::npos) << edge.offset_warning;
}

TEST(EvaluateSteps, AssociationCountsAFrameFoundTwiceOnceAndRefusesMoreThanExpected) {
  const Trajectory gt = randomWalk(10, 3);
  Trajectory est;  // frames 0-5, with two poses each of frames 4 and 5
  for (std::size_t i = 0; i < 6; ++i) {
    est.push(gt.stamps[i], gt.poses[i]);
    if (i >= 4) est.push(gt.stamps[i] + 0.004, gt.poses[i]);
  }
  EvalOptions o;  // evo's association: each pose of the shorter estimate to its nearest frame
  EvalResult r;
  associateForEvaluation(gt, est, o, r);
  EXPECT_EQ(r.gt_poses, 10u);
  EXPECT_EQ(r.est_poses, 8u);
  EXPECT_EQ(r.matched, 8u);
  EXPECT_EQ(r.expected_frames, 10u);
  EXPECT_EQ(r.registered_frames, 6u);  // frames 4 and 5 once each
  EXPECT_DOUBLE_EQ(r.registered_fraction, 0.6);
  o.expected_frames = 20;  // the run was asked for 20 frames
  EvalResult of20;
  associateForEvaluation(gt, est, o, of20);
  EXPECT_DOUBLE_EQ(of20.registered_fraction, 0.3);
  o.expected_frames = 5;  // more distinct frames found than asked for cannot be
  EvalResult bad;
  EXPECT_THROW(associateForEvaluation(gt, est, o, bad), std::invalid_argument);
  Trajectory two;
  two.push(gt.stamps[0], gt.poses[0]);
  two.push(gt.stamps[1], gt.poses[1]);
  o.expected_frames = 0;
  EXPECT_THROW(associateForEvaluation(gt, two, o, bad), std::invalid_argument);  // too few to align
  o.alignment = Alignment::None;
  EXPECT_NO_THROW(associateForEvaluation(gt, two, o, bad));
}

TEST(EvaluateSteps, AlignmentRecoversTheSimilarityFromTheFirstNToAlignPoses) {
  const Trajectory gt = randomWalk(40, 4);
  const Sim3 S = someSimilarity();
  Trajectory est = inverseOf(gt, S);
  for (std::size_t i = 10; i < est.size(); ++i) est.poses[i](0, 3) += 5.0;  // wrong after pose 10
  EvalOptions o;
  o.n_to_align = 10;
  EvalResult r;
  const Aligned a = align(gt, est, o, r);
  EXPECT_NEAR(r.alignment.s, 2.5, 1e-9);
  EXPECT_LT((r.alignment.R - S.R).norm(), 1e-9);
  EXPECT_LT((a.est.position(3) - gt.position(3)).norm(), 1e-9);
  EXPECT_GT((a.est.position(20) - gt.position(20)).norm(), 1.0);  // the wrong part stays wrong
  o.n_to_align = -1;
  EvalResult all;
  align(gt, est, o, all);
  EXPECT_GT(std::abs(all.alignment.s - 2.5), 1e-3) << "fitted on every pose, the wrong ones pull the fit";
  o.alignment = Alignment::Se3;
  EvalResult rigid;
  align(gt, inverseOf(gt, S), o, rigid);
  EXPECT_DOUBLE_EQ(rigid.alignment.s, 1.0);
  o.alignment = Alignment::None;
  EvalResult none;
  const Aligned kept = align(gt, est, o, none);
  EXPECT_EQ((kept.est.poses[0] - est.poses[0]).norm(), 0.0);
}

TEST(EvaluateSteps, AlignmentFitsTheTurnAboutACollinearGroundTruthOnItsOrientations) {
  Trajectory gt;
  for (int i = 0; i < 30; ++i) gt.push(0.1 * i, makePose(Eigen::AngleAxisd(0.02 * i, Vec3::UnitZ()).toRotationMatrix(), Vec3(0.1 * i, 0, 0)));
  Sim3 turn;
  turn.R = Eigen::AngleAxisd(0.4, Vec3::UnitX()).toRotationMatrix();  // about the line itself
  const Trajectory est = inverseOf(gt, turn);
  EvalOptions o;
  EvalResult r;
  const Aligned a = align(gt, est, o, r);
  ASSERT_TRUE(r.collinear_axis.has_value());
  EXPECT_NEAR(std::abs(r.collinear_axis->x()), 1.0, 1e-9);
  for (std::size_t i = 0; i < gt.size(); ++i) EXPECT_LT((a.est.poses[i] - gt.poses[i]).norm(), 1e-6) << i;
}

TEST(EvaluateSteps, RotationOffsetsFindAConstantCameraSideRotationAndRemoveItWhenAsked) {
  const Trajectory gt = randomWalk(50, 5);
  const Mat3 X = Eigen::AngleAxisd(0.2, Vec3(0, 1, 1).normalized()).toRotationMatrix();
  Trajectory est = gt;
  for (Pose& p : est.poses) p.block<3, 3>(0, 0) = p.block<3, 3>(0, 0) * X.transpose();  // gt_i = est_i X
  EvalOptions o;
  o.alignment = Alignment::None;
  EvalResult r;
  Aligned a{est, Mat3::Identity(), {}};
  rotationOffsets(gt, a, o, r);
  EXPECT_NEAR(r.orientation.camera_offset_deg, 0.2 * 180 / M_PI, 1e-6);
  EXPECT_NEAR(r.orientation.mean_without_camera_offset_deg, 0, 1e-6);
  EXPECT_FALSE(r.orientation.removed);
  EXPECT_GT((a.est.poses[7] - gt.poses[7]).norm(), 0.1) << "not removed unless asked";
  o.rotation_offset = RotationOffset::Estimate;
  EvalResult removed;
  rotationOffsets(gt, a, o, removed);
  EXPECT_TRUE(removed.orientation.removed);
  EXPECT_LT((a.est.poses[7] - gt.poses[7]).norm(), 1e-9);
}

TEST(EvaluateSteps, AbsoluteErrorsGiveTheLastPoseAndThePairwiseMean) {
  EvalResult r;
  r.gt_matched = randomWalk(5, 6);
  r.est_aligned = r.gt_matched;
  const double off[] = {0.1, 0.0, 0.3, 0.2, 0.4};
  for (std::size_t i = 0; i < 5; ++i) r.est_aligned.poses[i](1, 3) += off[i];
  absoluteErrors({}, EvalOptions(), r);
  EXPECT_NEAR(r.last_translation, 0.4, 1e-12);
  EXPECT_NEAR(r.pairwise_translation, 0.2, 1e-12);  // the mean
  EXPECT_NEAR(r.ape_translation.rmse, std::sqrt((0.01 + 0.09 + 0.04 + 0.16) / 5), 1e-12);
  EXPECT_NEAR(r.ape_translation.max, 0.4, 1e-12);
}

TEST(EvaluateSteps, RelativeErrorsPairConsecutiveFramesByDefault) {
  EvalResult r;
  r.gt_matched = randomWalk(30, 7);
  r.est_aligned = r.gt_matched;
  r.est_aligned.poses[15](2, 3) += 0.05;  // one pose off: the two pairs it is in are off by 5 cm
  absoluteErrors({}, EvalOptions(), r);
  relativeErrors(EvalOptions(), r);
  EXPECT_EQ(r.rpe_pairs, 29u);
  ASSERT_TRUE(r.rpe_translation.has_value());
  EXPECT_NEAR(r.rpe_translation->max, 0.05, 1e-9);
  EXPECT_NEAR(r.rpe_translation->rmse, std::sqrt(2 * 0.0025 / 29), 1e-9);
}

TEST(EvaluateSteps, CompletenessIsLeftOutWithItsReasonUnderIndexAssociation) {
  const Trajectory gt = randomWalk(20, 8);
  EvalOptions o;
  o.association = AssociationMode::Index;
  EvalResult r;
  r.gt_matched = gt;
  r.est_aligned = gt;
  absoluteErrors({}, o, r);
  completeness(gt, gt, o, r);
  EXPECT_FALSE(r.complete.has_value());
  EXPECT_NE(r.completeness_left_out.find("association: index"), std::string::npos);
  o.association = AssociationMode::Evo;
  r.expected_frames = 40;  // half the frames asked for were estimated, all within 1 cm
  completeness(gt, gt, o, r);
  ASSERT_EQ(r.coverage.size(), o.coverage_thresholds_m.size());
  EXPECT_DOUBLE_EQ(r.coverage[0], 0.5);
}

TEST(EvaluateSteps, PlausibilityMarksABrokenAlignedResultAndRefusesNonFiniteFigures) {
  EvalResult r;
  r.gt_matched = randomWalk(30, 9);
  r.est_aligned = r.gt_matched;
  for (Pose& p : r.est_aligned.poses) p(0, 3) += 10.0;  // 10 m off on a walk of a few metres
  absoluteErrors({}, EvalOptions(), r);
  checkPlausibility(r.gt_matched, r.est_aligned, EvalOptions(), r);
  EXPECT_NE(r.diverged_reason.find("of the trajectory's extent"), std::string::npos) << r.diverged_reason;
  EXPECT_GT(r.extent_m, 0);
  EvalOptions none;
  none.alignment = Alignment::None;  // unaligned: nothing to judge it by
  EvalResult unaligned = r;
  unaligned.diverged_reason.clear();
  checkPlausibility(r.gt_matched, r.est_aligned, none, unaligned);
  EXPECT_TRUE(unaligned.diverged_reason.empty());
  EvalResult scale = r;
  scale.diverged_reason.clear();
  scale.alignment.s = 1e-5;
  checkPlausibility(r.gt_matched, r.est_aligned, EvalOptions(), scale);
  EXPECT_NE(scale.diverged_reason.find("degenerate"), std::string::npos);
  EvalResult nan = r;
  nan.ape_translation.rmse = std::nan("");
  EXPECT_THROW(checkPlausibility(r.gt_matched, r.est_aligned, EvalOptions(), nan), std::invalid_argument);
}

}  // namespace
}  // namespace bench
