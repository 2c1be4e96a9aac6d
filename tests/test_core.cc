// Numerics: alignment, association, pair selection, statistics, trajectory checks.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

#include "src/core/evaluate.h"
#include "src/core/geometry.h"
#include "tests/random_walk.h"

namespace bench {
namespace {

TEST(Geometry, UmeyamaRecoversSimilarity) {
  const Trajectory gt = randomWalk(50, 1);
  Sim3 S;
  S.R = Eigen::AngleAxisd(0.7, Vec3(1, 2, 3).normalized()).toRotationMatrix();
  S.t = Vec3(4, -2, 1);
  S.s = 2.5;
  Eigen::Matrix3Xd x = gt.positions();
  Eigen::Matrix3Xd y(3, x.cols());
  for (int i = 0; i < x.cols(); ++i) y.col(i) = S.apply(Vec3(x.col(i)));
  const Sim3 f = umeyamaAlignment(x, y, true);
  EXPECT_NEAR(f.s, 2.5, 1e-12);
  EXPECT_LT((f.R - S.R).norm(), 1e-12);
  EXPECT_LT((f.t - S.t).norm(), 1e-11);
  const Sim3 r = umeyamaAlignment(x, y, false);
  EXPECT_DOUBLE_EQ(r.s, 1.0);
}

// A mirror image of the truth: the best orthogonal map is a reflection, but an alignment is a
// rotation (det +1): Umeyama's sign correction keeps it one, and the mirrored estimate keeps its error.
TEST(Geometry, UmeyamaNeverReturnsAReflection) {
  const Trajectory gt = randomWalk(60, 5);
  Eigen::Matrix3Xd x = gt.positions(), y = gt.positions();
  for (int i = 0; i < x.cols(); ++i) x(0, i) = -x(0, i);  // mirrored in the y-z plane
  for (bool scale : {true, false}) {
    const Sim3 f = umeyamaAlignment(x, y, scale);
    EXPECT_NEAR(f.R.determinant(), 1.0, 1e-12) << scale;
    EXPECT_LT((f.R.transpose() * f.R - Mat3::Identity()).norm(), 1e-12);
    double sse = 0;
    for (int i = 0; i < x.cols(); ++i) sse += (f.apply(Vec3(x.col(i))) - y.col(i)).squaredNorm();
    EXPECT_GT(sse, 1e-3) << "a rotation cannot undo a mirror";
  }
}

TEST(Geometry, UmeyamaRejectsDegenerateInput) {
  Eigen::Matrix3Xd x = Eigen::Matrix3Xd::Zero(3, 5);
  EXPECT_THROW(umeyamaAlignment(x, x, true), std::invalid_argument);
  EXPECT_THROW(umeyamaAlignment(Eigen::Matrix3Xd::Zero(3, 1), Eigen::Matrix3Xd::Zero(3, 1), false), std::invalid_argument);
}

TEST(Geometry, RotationAngleAndEuler) {
  const Mat3 R = Eigen::AngleAxisd(0.25, Vec3::UnitZ()).toRotationMatrix();
  EXPECT_NEAR(rotationAngle(R), 0.25, 1e-15);
  EXPECT_NEAR(rotationAngle(Eigen::AngleAxisd(M_PI - 1e-9, Vec3::UnitX()).toRotationMatrix()), M_PI - 1e-9, 1e-7);
  EXPECT_NEAR(rotationAngle(Eigen::AngleAxisd(1e-9, Vec3::UnitY()).toRotationMatrix()), 1e-9, 1e-20);
  const Mat3 Q = Eigen::AngleAxisd(0.3, Vec3::UnitZ()).toRotationMatrix() * Eigen::AngleAxisd(-0.2, Vec3::UnitY()).toRotationMatrix() *
                 Eigen::AngleAxisd(0.1, Vec3::UnitX()).toRotationMatrix();
  const Vec3 ypr = yawPitchRoll(Q);
  EXPECT_NEAR(ypr[0], 0.3, 1e-12);
  EXPECT_NEAR(ypr[1], -0.2, 1e-12);
  EXPECT_NEAR(ypr[2], 0.1, 1e-12);
}

TEST(Sync, EvoNearestWithinMaxDiffNotOneToOne) {
  Trajectory a, b;
  for (double t : {0.0, 1.0, 2.0, 3.0}) a.push(t, Pose::Identity());
  for (double t : {0.004, 0.006, 2.02, 2.995, 5.0}) b.push(t, Pose::Identity());
  // a is shorter: for each stamp of a, nearest of b within 0.01.
  const Association m = associate(a, b, AssociationMode::Evo, 0.01);
  ASSERT_EQ(m.size(), 2u);
  EXPECT_EQ(m.ref[0], 0u);
  EXPECT_EQ(m.est[0], 0u);
  EXPECT_EQ(m.ref[1], 3u);
  EXPECT_EQ(m.est[1], 3u);
  // An exact tie goes to the first stamp, as numpy's argmin does.
  Trajectory c, d;
  c.push(1.0, Pose::Identity());
  d.push(0.75, Pose::Identity());
  d.push(1.25, Pose::Identity());
  d.push(7.0, Pose::Identity());
  const Association tie = associate(c, d, AssociationMode::Evo, 0.5);
  ASSERT_EQ(tie.size(), 1u);
  EXPECT_EQ(tie.est[0], 0u);
}

TEST(Sync, TumGreedyOneToOneStrictlyBelowMaxDiff) {
  Trajectory a, b;
  for (double t : {0.0, 0.01, 1.0}) a.push(t, Pose::Identity());
  for (double t : {0.004, 1.02}) b.push(t, Pose::Identity());
  const Association m = associate(a, b, AssociationMode::Tum, 0.02);
  ASSERT_EQ(m.size(), 1u);  // 0.004 goes to 0.0 (closer than 0.01); 1.02 is exactly 0.02 away: excluded
  EXPECT_EQ(m.ref[0], 0u);
  EXPECT_EQ(m.est[0], 0u);
}

TEST(Metrics, RpePairsByFramesAndMetres) {
  Trajectory t;
  for (int i = 0; i < 11; ++i) t.push(i, makePose(Mat3::Identity(), Vec3(0.5 * i, 0, 0)));
  RpeOptions o;
  o.delta = 2;
  EXPECT_EQ(rpePairs(t, o).size(), 5u);  // (0,2) (2,4) ... (8,10)
  o.all_pairs = true;
  EXPECT_EQ(rpePairs(t, o).size(), 9u);
  o.unit = DeltaUnit::Meters;
  o.delta = 1.0;
  o.all_pairs = false;
  const auto c = rpePairs(t, o);  // marks at 1 m: indices 2, 4, 6, 8, 10
  ASSERT_EQ(c.size(), 4u);
  EXPECT_EQ(c[0].first, 2u);
  EXPECT_EQ(c[0].second, 4u);
  o.all_pairs = true;
  const auto ap = rpePairs(t, o);  // every i with j = i + 2 while in range
  ASSERT_EQ(ap.size(), 9u);
  EXPECT_EQ(ap[0].second, 2u);
}

TEST(Metrics, PerfectEstimateHasZeroErrorAfterSim3) {
  const Trajectory gt = randomWalk(200, 3);
  Sim3 S;
  S.R = Eigen::AngleAxisd(-1.1, Vec3(0, 1, 1).normalized()).toRotationMatrix();
  S.t = Vec3(1, 2, 3);
  S.s = 0.3;
  Trajectory est = gt;
  for (Pose& p : est.poses) p = S.apply(p);
  EvalOptions o;
  const EvalResult r = evaluate(gt, est, o);
  EXPECT_EQ(r.matched, 200u);
  EXPECT_NEAR(r.alignment.s, 1 / 0.3, 1e-9);
  EXPECT_LT(r.ape_translation.rmse, 1e-9);
  EXPECT_LT(r.ape_rotation_deg.rmse, 1e-6);
  EXPECT_LT(r.rpe_translation->rmse, 1e-9);
  EXPECT_NEAR(r.registered_fraction, 1.0, 0);
}

// Ground truth on a straight line (ViSP's Castle-simu is one): the positions leave the turn about
// the line free; without the orientation fit Umeyama's answer is set by the estimate's noise and
// the rotation errors come out at tens of degrees for a perfect estimate.
TEST(Metrics, CollinearGroundTruthTurnIsFittedOnOrientations) {
  std::mt19937 rng(5);
  std::normal_distribution<double> N(0, 1);
  Trajectory gt;
  const Vec3 dir = Vec3(1, 0.2, -0.1).normalized();
  for (int i = 0; i < 40; ++i) {
    const Mat3 R = Eigen::AngleAxisd(0.02 * i, Vec3(0, 0, 1)).toRotationMatrix() * Eigen::AngleAxisd(0.3, Vec3(1, 0, 0)).toRotationMatrix();
    gt.push(i * 0.1, makePose(R, Vec3(0.1, 0.3, 0.5) + dir * (0.01 * i)));
  }
  Sim3 S;
  S.R = Eigen::AngleAxisd(2.0, Vec3(0.3, -1, 0.4).normalized()).toRotationMatrix();
  S.t = Vec3(1, -2, 0.5);
  S.s = 1.7;
  Trajectory est = gt;
  for (Pose& p : est.poses) {
    p = S.apply(p);
    p.block<3, 1>(0, 3) += Vec3(N(rng), N(rng), N(rng)) * 2e-4;  // the estimate's noise, off the line
  }
  ASSERT_TRUE(collinearAxis(gt.positions()).has_value());
  EXPECT_LT(std::abs(std::abs(collinearAxis(gt.positions())->dot(dir)) - 1), 1e-9);
  // Umeyama alone: positions fit, orientations do not.
  const Sim3 plain = umeyamaAlignment(est.positions(), gt.positions(), true);
  const Mat3 off = plain.R * S.R;  // identity when the turn is right
  EXPECT_GT(std::acos(std::clamp((off.trace() - 1) / 2, -1.0, 1.0)), 0.1);
  EvalOptions o;
  const EvalResult r = evaluate(gt, est, o);
  ASSERT_TRUE(r.collinear_axis.has_value());
  EXPECT_LT(r.ape_translation.rmse, 5e-4);
  EXPECT_LT(r.ape_rotation_deg.rmse, 0.05);
  EXPECT_TRUE(r.diverged_reason.empty()) << r.diverged_reason;
  // A trajectory that spreads in two directions is left to Umeyama (evo's figures unchanged).
  EXPECT_FALSE(collinearAxis(randomWalk(50, 1).positions()).has_value());
  EXPECT_FALSE(evaluate(randomWalk(50, 1), randomWalk(50, 1), o).collinear_axis.has_value());
}

// Robust alignment: 10 % of the poses displaced by about a metre. Plain Umeyama is pulled away;
// RANSAC and Huber find the fit of the clean 90 %, and the inliers' ATE is the clean ATE.
TEST(Metrics, RobustAlignmentIgnoresGrossOutliers) {
  const Trajectory gt = randomWalk(300, 12);
  std::mt19937 rng(4);
  std::normal_distribution<double> N(0, 1);
  Sim3 S;
  S.R = Eigen::AngleAxisd(1.1, Vec3(0.4, -1, 0.3).normalized()).toRotationMatrix();
  S.t = Vec3(-2, 1, 3);
  S.s = 0.7;
  Trajectory clean = gt;
  for (Pose& p : clean.poses) {
    p.block<3, 1>(0, 3) += Vec3(N(rng), N(rng), N(rng)) * 0.005;
    p = S.apply(p);
  }
  Trajectory dirty = clean;
  std::vector<bool> outlier(gt.size(), false);
  for (std::size_t i = 5; i < dirty.size(); i += 10) {
    dirty.poses[i].block<3, 1>(0, 3) += S.s * Vec3(0.8 + 0.4 * std::abs(N(rng)), -0.9, 0.5);  // ~1.3 m in ground-truth metres
    outlier[i] = true;
  }
  EvalOptions o;
  const EvalResult ref = evaluate(gt, clean, o);
  const EvalResult plain = evaluate(gt, dirty, o);
  double clean_inliers = 0;  // the clean trajectory's ATE over the poses that are not outliers
  {
    std::vector<double> e;
    for (std::size_t i = 0; i < gt.size(); ++i)
      if (!outlier[i]) e.push_back(ref.per_pose.translation[i]);
    clean_inliers = computeStats(e).rmse;
  }
  EXPECT_GT((plain.alignment.t - ref.alignment.t).norm(), 0.05) << "the outliers pull a plain fit";
  for (RobustMethod m : {RobustMethod::Ransac, RobustMethod::Huber}) {
    o.robust.method = m;
    const EvalResult r = evaluate(gt, dirty, o);
    SCOPED_TRACE(toString(m));
    ASSERT_TRUE(r.ape_translation_inliers.has_value());
    std::printf("%s: alignment %.4f m and scale %.5f from the clean fit, inlier ATE %.5f m (clean %.5f, plain %.5f)\n", toString(m),
                (r.alignment.t - ref.alignment.t).norm(), r.alignment.s - ref.alignment.s, r.ape_translation_inliers->rmse, clean_inliers,
                plain.ape_translation.rmse);
    // RANSAC drops the outliers; Huber bounds their pull (each still pulls with force k).
    const double tol = m == RobustMethod::Ransac ? 1.0 : 5.0;
    EXPECT_LT((r.alignment.t - ref.alignment.t).norm(), 2e-3 * tol);
    EXPECT_NEAR(r.alignment.s, ref.alignment.s, 1e-3 * tol);
    EXPECT_NEAR(r.ape_translation_inliers->rmse, clean_inliers, 2e-4 * tol);
    EXPECT_GT(r.ape_translation.rmse, 0.3) << "the plain APE still counts the outliers";
    EXPECT_EQ(r.align_points, 300u);
    if (m == RobustMethod::Ransac) {
      // Every outlier out; (nearly) every clean pose in: 3 sigma keeps 97 % of a 3-D Gaussian's norms.
      EXPECT_LE(r.align_inliers, 270u);
      EXPECT_GE(r.align_inliers, 255u);
    }
  }
  // A given threshold is used as it is.
  o.robust.method = RobustMethod::Ransac;
  o.robust.threshold = 0.5;
  const EvalResult given = evaluate(gt, dirty, o);
  EXPECT_EQ(given.robust_threshold, 0.5);
  EXPECT_EQ(given.align_inliers, 270u);
  // Not without an alignment, nor with a rotation fitted on orientations; a negative threshold is an error.
  {
    EvalOptions none = o;
    none.alignment = Alignment::None;
    EXPECT_THROW(evaluate(gt, dirty, none), std::invalid_argument);
    none.robust.method = RobustMethod::None;
    none.rotation_fit = RotationFit::Orientations;
    EXPECT_THROW(evaluate(gt, dirty, none), std::invalid_argument);
  }
  o.rotation_fit = RotationFit::Orientations;
  EXPECT_THROW(evaluate(gt, dirty, o), std::invalid_argument);
  o.rotation_fit = RotationFit::Positions;
  o.robust.threshold = -1;
  EXPECT_THROW(evaluate(gt, dirty, o), std::invalid_argument);
  // Without outliers the robust fit is the plain one.
  o.robust.threshold = 0;
  o.robust.method = RobustMethod::Huber;
  EXPECT_LT((evaluate(gt, clean, o).alignment.t - ref.alignment.t).norm(), 5e-4);
}

// A known clock offset: the ground truth at 100 Hz, the estimate at 30 Hz whose stamps run 0.137 s
// behind, in its own frame with 2 mm noise. The search finds the offset to well within a frame.
TEST(Metrics, TimeOffsetIsFoundAndUsed) {
  auto at = [](double t) {
    const Vec3 p(1.5 * std::sin(0.9 * t), 1.0 * std::cos(0.6 * t), 0.3 * std::sin(1.7 * t));
    const Mat3 R = Eigen::AngleAxisd(0.8 * std::sin(0.5 * t), Vec3(0.2, 1, 0.1).normalized()).toRotationMatrix();
    return makePose(R, p);
  };
  Trajectory gt, est;
  for (int i = 0; i <= 2000; ++i) gt.push(100.0 + 0.01 * i, at(0.01 * i));
  std::mt19937 rng(8);
  std::normal_distribution<double> N(0, 0.002);
  const double offset = 0.137;
  Sim3 S;
  S.R = Eigen::AngleAxisd(0.7, Vec3(1, 0, 1).normalized()).toRotationMatrix();
  S.s = 0.3;
  for (int i = 0; i < 540; ++i) {
    const double t = 1.0 + i / 30.0;  // true time since 100 s
    Pose p = at(t);
    p.block<3, 1>(0, 3) += Vec3(N(rng), N(rng), N(rng));
    est.push(100.0 + t - offset, S.apply(p));  // the estimate's clock is 0.137 s behind
  }
  EvalOptions o;
  o.max_diff = 0.02;
  const EvalResult plain = evaluate(gt, est, o);
  o.time_offset = EvalOptions::TimeOffset::Estimate;
  const EvalResult found = evaluate(gt, est, o);
  ASSERT_TRUE(found.offset_search.has_value());
  std::printf("time offset: found %.5f s for 0.137 s; ATE %.4f m without, %.4f m with\n", found.time_offset_s, plain.ape_translation.rmse,
              found.ape_translation.rmse);
  EXPECT_NEAR(found.time_offset_s, offset, 0.003) << "well within a frame period (33 ms)";
  EXPECT_GT(plain.ape_translation.rmse, 0.05);
  EXPECT_LT(found.ape_translation.rmse, 0.012);  // 2 mm noise and the ground truth's 10 ms sampling
  // The curve has its minimum near the offset and rises away from it.
  double lo = 1e9, lo_at = 0;
  for (const auto& [off, e] : found.offset_search->curve)
    if (e < lo) lo = e, lo_at = off;
  EXPECT_NEAR(lo_at, offset, 1.0 / 60 + 1e-9);
  EXPECT_GT(found.offset_search->curve.front().second, 5 * lo);
  // A given offset is used as it is; none leaves the stamps alone.
  o.time_offset = EvalOptions::TimeOffset::Given;
  o.time_offset_s = offset;
  const EvalResult given = evaluate(gt, est, o);
  EXPECT_EQ(given.time_offset_s, offset);
  EXPECT_FALSE(given.offset_search.has_value());
  EXPECT_NEAR(given.ape_translation.rmse, found.ape_translation.rmse, 2e-3);
  // Outside the range it is not found (the best within it is at its edge).
  o.time_offset = EvalOptions::TimeOffset::Estimate;
  o.offset_range = 0.05;
  const EvalResult edge = evaluate(gt, est, o);
  EXPECT_NEAR(edge.time_offset_s, 0.05, 0.01);
  EXPECT_NE(edge.offset_warning.find("at the edge of its search range"), std::string::npos) << "never a silent edge value";
  EXPECT_TRUE(found.offset_warning.empty()) << found.offset_warning;
  EvalOptions bad;
  EXPECT_THROW(parseTimeOffset("soon", bad), std::invalid_argument);
  parseTimeOffset("-0.25", bad);
  EXPECT_EQ(bad.time_offset, EvalOptions::TimeOffset::Given);
  EXPECT_EQ(bad.time_offset_s, -0.25);
  EXPECT_EQ(timeOffsetText(bad), "-0.25");
}

// posyaw (rpg_trajectory_evaluation's 4-DoF alignment): a known yaw and translation are
// recovered; the yaw is the least-squares one (against a dense 1-D search); a tilt the estimate
// has is left in the errors (sim3 would take it away); posyaw_scale adds the scale.
TEST(Metrics, PosYawAlignmentRecoversYawAndKeepsTilt) {
  const Trajectory gt = randomWalk(200, 21);
  std::mt19937 rng(2);
  std::normal_distribution<double> N(0, 0.003);
  Sim3 S;  // ground truth -> estimate frame: a yaw of 0.6 rad and a shift
  S.R = Eigen::AngleAxisd(0.6, Vec3::UnitZ()).toRotationMatrix();
  S.t = Vec3(4, -2, 1);
  Trajectory est = gt;
  for (Pose& p : est.poses) {
    p.block<3, 1>(0, 3) += Vec3(N(rng), N(rng), N(rng));
    p = S.apply(p);
  }
  EvalOptions o;
  o.alignment = Alignment::PosYaw;
  const EvalResult r = evaluate(gt, est, o);
  EXPECT_NEAR(std::atan2(r.alignment.R(1, 0), r.alignment.R(0, 0)), -0.6, 1e-3);
  EXPECT_EQ(r.alignment.s, 1.0);
  EXPECT_LT((r.alignment.R.col(2) - Vec3::UnitZ()).norm(), 1e-12) << "only a turn about z";
  EXPECT_LT(r.ape_translation.rmse, 0.007);
  // The yaw minimises the position error: no yaw of a dense search does better.
  const Eigen::Matrix3Xd x = est.positions(), y = gt.positions();
  auto cost = [&](double t) {
    const Sim3 T = alignmentWithRotation(x, y, Eigen::AngleAxisd(t, Vec3::UnitZ()).toRotationMatrix(), false);
    double c = 0;
    for (Eigen::Index i = 0; i < x.cols(); ++i) c += (T.apply(Vec3(x.col(i))) - y.col(i)).squaredNorm();
    return c;
  };
  const double found = std::atan2(r.alignment.R(1, 0), r.alignment.R(0, 0));
  for (double t = -M_PI; t < M_PI; t += 1e-3) EXPECT_GE(cost(t), cost(found) - 1e-12) << t;
  // A tilted estimate (2 degrees about x): posyaw cannot take the tilt out, sim3 can.
  Trajectory tilted = est;
  Sim3 tilt;
  tilt.R = Eigen::AngleAxisd(2 * M_PI / 180, Vec3::UnitX()).toRotationMatrix();
  for (Pose& p : tilted.poses) p = tilt.apply(p);
  const EvalResult yaw_only = evaluate(gt, tilted, o);
  EXPECT_GT(yaw_only.ape_rotation_deg.mean, 1.5);
  EvalOptions sim3;
  EXPECT_LT(evaluate(gt, tilted, sim3).ape_rotation_deg.mean, 0.2);
  // With scale.
  Trajectory half = est;
  Sim3 h;
  h.s = 0.5;
  for (Pose& p : half.poses) p = h.apply(p);
  o.alignment = Alignment::PosYawScale;
  const EvalResult scaled = evaluate(gt, half, o);
  EXPECT_NEAR(scaled.alignment.s, 2.0, 5e-3);
  EXPECT_LT(scaled.ape_translation.rmse, 0.007);
  EXPECT_EQ(parseAlignment("posyaw"), Alignment::PosYaw);
  EXPECT_STREQ(toString(Alignment::PosYawScale), "posyaw_scale");
  o.robust.method = RobustMethod::Ransac;
  EXPECT_THROW(evaluate(gt, half, o), std::invalid_argument);
}

// Relative errors over sub-trajectory lengths (rpg's definition) on constructions whose errors are
// known: a 20 m straight walk (0.1 m a pose) read 10 % too long, and one whose heading drifts by
// 1 mrad a pose.
TEST(Metrics, RelativeErrorsOverLengths) {
  Trajectory gt, longer, turning;
  for (int i = 0; i <= 200; ++i) {
    gt.push(0.1 * i, makePose(Mat3::Identity(), Vec3(0.1 * i, 0, 0)));
    longer.push(0.1 * i, makePose(Mat3::Identity(), Vec3(0.11 * i, 0, 0)));
    turning.push(0.1 * i, makePose(Eigen::AngleAxisd(0.001 * i, Vec3::UnitZ()).toRotationMatrix(), Vec3(0.1 * i, 0, 0)));
  }
  EvalOptions o;
  o.alignment = Alignment::None;
  o.relative_lengths = {2.0, 30.0};
  const EvalResult r = evaluate(gt, longer, o);
  ASSERT_EQ(r.relative_lengths.size(), 2u);
  const auto& l2 = r.relative_lengths[0];
  // Starts 0..183: the end within 0.2 x 2 m of 2 m further (the last ones end early, at the walk's end).
  EXPECT_EQ(l2.pairs, 184u);
  EXPECT_NEAR(l2.translation.median, 0.2, 1e-9);  // 10 % of 2 m
  EXPECT_NEAR(l2.translation_percent.median, 10.0, 1e-7);
  EXPECT_NEAR(l2.translation.max, 0.2, 1e-9);
  EXPECT_LT(l2.rotation_deg.max, 1e-9);
  EXPECT_LT(l2.yaw_deg.max, 1e-9);
  EXPECT_EQ(r.relative_lengths[1].pairs, 0u) << "longer than the walk: no pairs";
  const EvalResult t = evaluate(gt, turning, o);
  const double twenty_mrad = 20 * 0.001 * 180 / M_PI;  // 2 m = 20 poses of 1 mrad
  EXPECT_NEAR(t.relative_lengths[0].rotation_deg.median, twenty_mrad, 1e-9);
  EXPECT_NEAR(t.relative_lengths[0].yaw_deg.median, twenty_mrad, 1e-9);
  EXPECT_NEAR(t.relative_lengths[0].rotation_deg.max, twenty_mrad, 1e-9);
  // auto: 10-50 % of the 20 m path.
  o.relative_lengths.clear();
  o.relative_lengths_auto = true;
  const EvalResult a = evaluate(gt, longer, o);
  ASSERT_EQ(a.relative_lengths.size(), 5u);
  for (int k = 0; k < 5; ++k) EXPECT_NEAR(a.relative_lengths[static_cast<std::size_t>(k)].length, 2.0 * (k + 1), 1e-9);
  EXPECT_NEAR(a.relative_lengths[4].translation_percent.median, 10.0, 1e-7);
  o.relative_lengths_auto = false;
  o.relative_lengths = {-1};
  EXPECT_THROW(evaluate(gt, longer, o), std::invalid_argument);
}

// Pose AUC as COLMAP's benchmark computes it, against areas worked out by hand.
TEST(Metrics, PoseAucByHand) {
  std::vector<double> e;
  for (int k = 0; k < 10; ++k) e.push_back(0.01 * k);
  // Recall (k + 1) / 10 at 0.01 k: trapezoids up to 0.05 (0.0175), then recall 0.6 to 0.055.
  EXPECT_NEAR(aucPercent(e, {0.055})[0], 100 * (0.0175 + 0.005 * 0.6) / 0.055, 1e-9);
  EXPECT_NEAR(recallPercent(e, {0.055})[0], 60.0, 1e-12);
  // Half the images not registered: never recalled.
  EXPECT_NEAR(aucPercent({0.0, std::numeric_limits<double>::infinity()}, {1.0})[0], 50.0, 1e-12);
  // Errors below the ground truth's accuracy count as none: 0.01 -> 0 (recall 0.5 from the start).
  EXPECT_NEAR(aucPercent({0.01, 0.03}, {0.04}, 0.02)[0], 100 * (0.01 + 0.0075 + 0.01) / 0.04, 1e-9);
  EXPECT_THROW(aucPercent({}, {1.0}), std::invalid_argument);
  // Six registered frames of seven; one camera turned 3 degrees (the relative pairs it is in: 10 of
  // the 30 measured), the seventh's 12 pairs at 180.
  Trajectory gt, est;
  for (int i = 0; i < 6; ++i) {
    const Pose p = makePose(Eigen::AngleAxisd(0.3 * i, Vec3(0.1, 1, 0.2).normalized()).toRotationMatrix(), Vec3(i, 0.5 * i * i, 0.2 * i));
    gt.push(i, p);
    est.push(i, p);
  }
  EvalOptions o;
  o.alignment = Alignment::None;
  o.pose_auc = true;
  o.expected_frames = 7;
  const EvalResult same = evaluate(gt, est, o);
  ASSERT_TRUE(same.pose_auc.has_value());
  EXPECT_EQ(same.pose_auc->frames, 7u);
  EXPECT_EQ(same.pose_auc->pairs, 42u);
  for (double a : same.pose_auc->abs_auc) EXPECT_NEAR(a, 600.0 / 7, 1e-9);
  for (double a : same.pose_auc->rel_auc) EXPECT_NEAR(a, 3000.0 / 42, 1e-9);
  est.poses[2].block<3, 3>(0, 0) = est.poses[2].block<3, 3>(0, 0) * Eigen::AngleAxisd(3 * M_PI / 180, Vec3::UnitX()).toRotationMatrix();
  const EvalResult turned = evaluate(gt, est, o);
  // At 5 degrees: 20 pairs at 0, 10 at 3, 12 at 180 of 42: (3 x (20 + 21) / 2 + 2 x 30) / 42 / 5.
  EXPECT_NEAR(turned.pose_auc->rel_auc[2], 100 * (3 * 41.0 / 2 + 2 * 30) / 42 / 5, 1e-6);
  EXPECT_NEAR(turned.pose_auc->rel_recall[2], 100 * 30.0 / 42, 1e-9);
  EXPECT_NEAR(turned.pose_auc->rel_recall[1], 100 * 20.0 / 42, 1e-9);  // 2 degrees: the turned camera's pairs out
  EXPECT_NEAR(turned.pose_auc->abs_auc[0], 600.0 / 7, 1e-9) << "a turn moves no centre";
}

// Completeness (ETH3D's definition): an estimate that is perfect but loses the last 20 of 100
// frames has a plain ATE of 0; filled with its last pose, the lost frames cost their distance from
// it. A lost stretch in the middle is interpolated across.
TEST(Metrics, CompletenessChargesLostFrames) {
  Trajectory gt;
  for (int i = 0; i < 100; ++i) {
    const double s = 0.05 * i;
    gt.push(10 + 0.1 * i,
            makePose(Eigen::AngleAxisd(0.5 * s, Vec3::UnitZ()).toRotationMatrix(), Vec3(2 * std::sin(s), 2 * std::cos(s) - 2, 0.1 * s)));
  }
  Trajectory tail_lost, middle_lost;
  for (std::size_t i = 0; i < gt.size(); ++i) {
    if (i < 80) tail_lost.push(gt.stamps[i], gt.poses[i]);
    if (i < 40 || i >= 60) middle_lost.push(gt.stamps[i], gt.poses[i]);
  }
  EvalOptions o;
  o.alignment = Alignment::None;
  o.completeness = true;
  const EvalResult r = evaluate(gt, tail_lost, o);
  EXPECT_LT(r.ape_translation.rmse, 1e-12) << "the plain ATE rewards losing track";
  ASSERT_TRUE(r.complete.has_value());
  EXPECT_EQ(r.complete->frames, 100u);
  EXPECT_EQ(r.complete->filled, 20u);
  double sq = 0;
  for (std::size_t k = 80; k < 100; ++k) sq += (gt.position(k) - gt.position(79)).squaredNorm();
  EXPECT_NEAR(r.complete->ate_rmse, std::sqrt(sq / 100), 1e-12);
  ASSERT_EQ(r.coverage.size(), 4u);
  for (double c : r.coverage) EXPECT_NEAR(c, 0.8, 1e-12) << "80 of 100 frames, each exact";
  // In the middle: interpolated between frames 39 and 60 (a chord of the arc).
  const EvalResult m = evaluate(gt, middle_lost, o);
  EXPECT_EQ(m.complete->filled, 20u);
  double msq = 0;
  for (std::size_t k = 40; k < 60; ++k) {
    const double f = (gt.stamps[k] - gt.stamps[39]) / (gt.stamps[60] - gt.stamps[39]);
    msq += (gt.position(k) - ((1 - f) * gt.position(39) + f * gt.position(60))).squaredNorm();
  }
  EXPECT_NEAR(m.complete->ate_rmse, std::sqrt(msq / 100), 1e-12);
  // Aligned (sim3): still charged, the alignment cannot hide 20 frames stuck in one place.
  o.alignment = Alignment::Sim3;
  EXPECT_GT(evaluate(gt, tail_lost, o).complete->ate_rmse, 0.1);
}

TEST(Metrics, KnownOffsetGivesKnownErrors) {
  const Trajectory gt = randomWalk(100, 4);
  Trajectory est = gt;
  const Mat3 dR = Eigen::AngleAxisd(0.1, Vec3::UnitZ()).toRotationMatrix();  // 0.1 rad yaw on every pose, body frame
  for (Pose& p : est.poses) p.block<3, 3>(0, 0) = p.block<3, 3>(0, 0) * dR;
  est.poses.back().block<3, 1>(0, 3) += Vec3(0.3, 0, 0.4);  // 0.5 m on the last pose
  EvalOptions o;
  o.alignment = Alignment::None;
  const EvalResult r = evaluate(gt, est, o);
  EXPECT_NEAR(r.last_translation, 0.5, 1e-12);
  EXPECT_NEAR(r.last_yaw_deg, 0.1 * 180 / M_PI, 1e-9);
  EXPECT_NEAR(r.last_pitch_deg, 0, 1e-9);
  EXPECT_NEAR(r.pairwise_translation, 0.5 / 100, 1e-12);
  EXPECT_NEAR(r.pairwise_yaw_deg, 0.1 * 180 / M_PI, 1e-9);
  EXPECT_NEAR(r.ape_rotation_deg.mean, 0.1 * 180 / M_PI, 1e-9);
}

// The divergence rule (docs/metrics.md) fires exactly above its bound: ATE rmse over a tenth of the
// trajectory's extent, on both sides of it.
TEST(Metrics, TheDivergenceRuleFiresAtItsBound) {
  const Trajectory gt = randomWalk(80, 3);
  int diverged = 0, sound = 0;
  for (double share : {0.05, 0.08, 0.095, 0.105, 0.12, 0.15}) {
    Trajectory est = gt;
    EvalOptions o;
    o.alignment = Alignment::Se3;
    const EvalResult clean = evaluate(gt, gt, o);
    // A zig-zag across the path that no rigid fit can take out: the ATE is its amplitude.
    for (std::size_t i = 0; i < est.size(); ++i) est.poses[i](2, 3) += (i % 2 ? 1.0 : -1.0) * share * clean.extent_m;
    const EvalResult r = evaluate(gt, est, o);
    const bool above = r.ape_translation.rmse > 0.10 * r.extent_m;  // the bound docs/metrics.md states
    EXPECT_EQ(!r.diverged_reason.empty(), above) << share << ": ATE " << r.ape_translation.rmse << " extent " << r.extent_m;
    (above ? diverged : sound) += 1;
  }
  EXPECT_GE(diverged, 2);
  EXPECT_GE(sound, 2);
}

// A frame whose error is exactly a coverage threshold is within it (<=): 0.5 m offsets, exact in
// binary, with no alignment to round them.
TEST(Metrics, CoverageCountsAFrameAtItsThreshold) {
  Trajectory gt, est;
  for (int i = 0; i < 8; ++i) {
    gt.push(i, makePose(Mat3::Identity(), Vec3(i, 0, 0)));
    est.push(i, makePose(Mat3::Identity(), Vec3(i + (i < 4 ? 0.5 : 0.25), 0, 0)));
  }
  EvalOptions o;
  o.alignment = Alignment::None;
  o.coverage_thresholds_m = {0.25, 0.5};
  const EvalResult r = evaluate(gt, est, o);
  ASSERT_EQ(r.coverage.size(), 2u);
  EXPECT_DOUBLE_EQ(r.coverage[0], 0.5);  // the four at exactly 0.25
  EXPECT_DOUBLE_EQ(r.coverage[1], 1.0);  // all eight within 0.5
}

TEST(Metrics, RegisteredFractionCountsMissingFrames) {
  const Trajectory gt = randomWalk(100, 5);
  std::vector<std::size_t> half;
  for (std::size_t i = 0; i < 100; i += 2) half.push_back(i);
  EvalOptions o;
  const EvalResult r = evaluate(gt, gt.subset(half), o);
  EXPECT_EQ(r.matched, 50u);
  EXPECT_DOUBLE_EQ(r.registered_fraction, 0.5);
}

TEST(Metrics, BadInputIsRejectedClearly) {
  const Trajectory gt = randomWalk(10, 6);
  Trajectory far = gt;
  for (double& s : far.stamps) s += 1000;
  EvalOptions o;
  try {
    evaluate(gt, far, o);
    FAIL() << "no overlap must throw";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("no overlap"), std::string::npos);
  }
  EXPECT_THROW(evaluate(gt, Trajectory(), o), std::invalid_argument);
  o.n_to_align = 0;
  EXPECT_THROW(evaluate(gt, gt, o), std::invalid_argument);
}

TEST(Stats, PopulationStdAndNumpyMedian) {
  const Stats s = computeStats({1, 2, 3, 4});
  EXPECT_DOUBLE_EQ(s.mean, 2.5);
  EXPECT_DOUBLE_EQ(s.median, 2.5);
  EXPECT_DOUBLE_EQ(s.std, std::sqrt(1.25));
  EXPECT_DOUBLE_EQ(s.rmse, std::sqrt(7.5));
  EXPECT_DOUBLE_EQ(s.sse, 30);
  EXPECT_DOUBLE_EQ(percentile({1, 2, 3, 4, 5}, 90), 4.6);
  EXPECT_THROW(computeStats({}), std::invalid_argument);
}

TEST(Trajectory, ChecksFiniteAndSorted) {
  Trajectory t;
  t.push(0, Pose::Identity());
  t.push(1, Pose::Identity());
  EXPECT_TRUE(checkTrajectory(t).ok());
  t.push(1, Pose::Identity());
  EXPECT_TRUE(checkTrajectory(t).ok());  // a repeated stamp is kept (real ground truth has them)
  EXPECT_EQ(countDuplicateStamps(t), 1u);
  t.push(0.5, Pose::Identity());
  EXPECT_EQ(checkTrajectory(t).index, 3);
  Trajectory n;
  n.push(0, Pose::Identity());
  n.poses[0](0, 3) = std::nan("");
  EXPECT_EQ(checkTrajectory(n).index, 0);
}

}  // namespace
}  // namespace bench
