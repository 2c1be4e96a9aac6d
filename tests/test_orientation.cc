// Rotation offsets (docs/metrics.md, "Rotation offsets"): a known camera-side extrinsic, a known
// error in the alignment's rotation and a known drift, each recovered or left alone as it must be.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "src/core/evaluate.h"
#include "src/core/geometry.h"
#include "src/core/orientation.h"

namespace bench {
namespace {
constexpr double kDeg = M_PI / 180.0;

Mat3 rot(double deg, const Vec3& axis) { return Eigen::AngleAxisd(deg * kDeg, axis.normalized()).toRotationMatrix(); }
double angleDeg(const Mat3& R) { return rotationAngle(R) / kDeg; }

// A hand-held walk: positions spread in all three directions, orientations turning about every
// axis by tens of degrees (so that a world-side and a camera-side rotation can be told apart).
Trajectory walk(std::size_t n, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> N(0, 1);
  Trajectory t;
  for (std::size_t i = 0; i < n; ++i) {
    const double s = static_cast<double>(i) / static_cast<double>(n);
    const Vec3 p(2.0 * std::sin(3 * s), 1.5 * std::cos(2 * s), 0.8 * std::sin(5 * s));
    const Mat3 R = rot(40 * std::sin(4 * s), Vec3::UnitY()) * rot(25 * std::cos(3 * s), Vec3::UnitX()) * rot(20 * std::sin(7 * s), Vec3::UnitZ());
    t.push(0.1 * static_cast<double>(i), makePose(R, p + 0.002 * Vec3(N(rng), N(rng), N(rng))));
  }
  return t;
}

// The estimate in its own frame (a similarity away) with orientation noise of `noise_deg`.
Trajectory inOwnFrame(const Trajectory& t, unsigned seed, double noise_deg) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> N(0, 1);
  Sim3 S;
  S.R = rot(70, Vec3(0.2, 1, -0.5));
  S.t = Vec3(3, -1, 2);
  S.s = 0.4;
  Trajectory out = t;
  for (Pose& p : out.poses) {
    p = S.apply(p);
    p.block<3, 3>(0, 0) = p.block<3, 3>(0, 0) * rot(noise_deg, Vec3(N(rng), N(rng), N(rng)));
  }
  return out;
}

TEST(RotationMean, RobustMeanIgnoresAMinorityOfOutliers) {
  std::mt19937 rng(3);
  std::normal_distribution<double> N(0, 1);
  const Mat3 truth = rot(30, Vec3(1, 2, 3));
  std::vector<Mat3> r;
  for (int i = 0; i < 200; ++i) r.push_back(truth * rot(0.2 * std::abs(N(rng)), Vec3(N(rng), N(rng), N(rng))));
  for (int i = 0; i < 60; ++i) r.push_back(rot(90 + 40 * std::abs(N(rng)), Vec3(N(rng), N(rng), N(rng))));  // 23 % far away
  EXPECT_LT(angleDeg(robustRotationMean(r).transpose() * truth), 0.2);
  EXPECT_GT(angleDeg(chordalMean(r).transpose() * truth), 1.0) << "the L2 mean is pulled away: the test must tell them apart";
}

TEST(RotationOffset, KnownCameraSideExtrinsicIsFoundAndRemoved) {
  const Trajectory gt = walk(300, 1);
  const Mat3 X = rot(5, Vec3(0.3, -1, 0.2));  // gt_i = est_i X: the ground truth's body frame is X away
  Trajectory est = inOwnFrame(gt, 2, 0.05);
  for (Pose& p : est.poses) p.block<3, 3>(0, 0) = p.block<3, 3>(0, 0) * X.transpose();
  EvalOptions o;
  const EvalResult plain = evaluate(gt, est, o);
  EXPECT_NEAR(plain.ape_rotation_deg.mean, 5.0, 0.1);
  EXPECT_LT(angleDeg(plain.orientation.camera_offset.transpose() * X), 0.05);
  EXPECT_NEAR(plain.orientation.camera_offset_deg, 5.0, 0.05);
  EXPECT_LT(plain.orientation.mean_without_camera_offset_deg, 0.1);
  EXPECT_FALSE(plain.orientation.removed);
  EXPECT_NE(plain.rotation_warning.find("5 deg"), std::string::npos) << plain.rotation_warning;
  o.rotation_offset = RotationOffset::Estimate;
  const EvalResult removed = evaluate(gt, est, o);
  EXPECT_TRUE(removed.orientation.removed);
  EXPECT_LT(removed.ape_rotation_deg.mean, 0.1);
  EXPECT_LT(removed.last_rotation_deg, 0.3);
  EXPECT_TRUE(removed.rotation_warning.empty()) << removed.rotation_warning;
  EXPECT_NEAR(removed.ape_translation.rmse, plain.ape_translation.rmse, 1e-12) << "a camera-side rotation moves no position";
  // The same with the rotation fitted on the orientations: both are fitted together.
  o.rotation_fit = RotationFit::Orientations;
  const EvalResult both = evaluate(gt, est, o);
  EXPECT_LT(both.ape_rotation_deg.mean, 0.1);
  EXPECT_LT(both.ape_translation.rmse, 0.004);
}

TEST(RotationOffset, AWrongAlignmentRotationIsFixedByFittingOrientations) {
  // Positions off by a turn of 4 degrees about the walk's centre (a biased position estimate),
  // orientations right: Umeyama turns the whole estimate by those 4 degrees.
  const Trajectory gt = walk(300, 3);
  Trajectory est = gt;
  const Mat3 T = rot(4, Vec3(1, 0.5, 0));
  const Vec3 c = gt.positions().rowwise().mean();
  for (Pose& p : est.poses) p.block<3, 1>(0, 3) = T * (Vec3(p.block<3, 1>(0, 3)) - c) + c;
  est = inOwnFrame(est, 4, 0.05);
  EvalOptions o;
  const EvalResult plain = evaluate(gt, est, o);
  EXPECT_NEAR(plain.ape_rotation_deg.mean, 4.0, 0.1);
  EXPECT_LT(plain.ape_translation.rmse, 0.003);
  // A world-side rotation on orientations that turn by tens of degrees is no camera-side constant:
  // the camera-side fit cannot take it, both sides together can.
  EXPECT_GT(plain.orientation.mean_without_camera_offset_deg, 1.0);
  EXPECT_LT(plain.orientation.mean_without_both_offsets_deg, 0.1);
  o.rotation_fit = RotationFit::Orientations;
  const EvalResult fitted = evaluate(gt, est, o);
  EXPECT_LT(fitted.ape_rotation_deg.mean, 0.1);
  EXPECT_LT(angleDeg(fitted.alignment.R * rot(70, Vec3(0.2, 1, -0.5))), 0.05) << "the alignment is the inverse of the estimate's frame";
  // The scale from the positions under the right rotation: 1/0.4 shrunk by cos(4 deg) (the positions' turn).
  EXPECT_NEAR(fitted.alignment.s, std::cos(4 * kDeg) / 0.4, 2e-3);
  // The positions now show the bias they have (a turn of 4 deg of a walk of ~1.5 m radius).
  EXPECT_GT(fitted.ape_translation.rmse, 0.05);
}

TEST(RotationOffset, DriftIsNotTakenForAConstant) {
  // Orientation drift growing from 0 to 6 degrees about one body axis: no constant removes it.
  const Trajectory gt = walk(301, 5);
  Trajectory est = inOwnFrame(gt, 6, 0.02);
  for (std::size_t i = 0; i < est.size(); ++i)
    est.poses[i].block<3, 3>(0, 0) = est.poses[i].block<3, 3>(0, 0) * rot(6.0 * static_cast<double>(i) / 300.0, Vec3::UnitZ());
  EvalOptions o;
  o.rotation_offset = RotationOffset::Estimate;
  const EvalResult r = evaluate(gt, est, o);
  // The L1 constant is the median drift (3 deg); what is left is the mean distance to it, 1.5 deg.
  EXPECT_NEAR(r.orientation.camera_offset_deg, 3.0, 0.15);
  EXPECT_NEAR(r.ape_rotation_deg.mean, 1.5, 0.15);
  EXPECT_GT(r.orientation.mean_without_both_offsets_deg, 0.75);  // both sides together take some of it, never most
  EXPECT_NEAR(r.ape_rotation_deg.max, 3.0, 0.2);
}

TEST(RotationOffset, NoWarningWhenAbsoluteAndRelativeErrorsAgree) {
  const Trajectory gt = walk(200, 7);
  const EvalResult r = evaluate(gt, inOwnFrame(gt, 8, 0.5), EvalOptions());
  EXPECT_TRUE(r.rotation_warning.empty()) << r.rotation_warning;
  EXPECT_LT(r.orientation.camera_offset_deg, 0.1);
  // And the default figures do not depend on the check: the same as with no check at all.
  EXPECT_NEAR(r.ape_rotation_deg.mean, r.orientation.mean_without_camera_offset_deg, 0.05);
}

}  // namespace
}  // namespace bench
