// Partial runs (docs/metrics.md, "Partial runs"): an alignment fitted to too few poses, or to
// poses that do not fix its rotation, is not a result. Built on a ring of 16 views (the object
// on a turntable where the baseline registered 3 of 16) and on the degenerate shapes.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "src/core/alignment_support.h"
#include "src/core/evaluate.h"

namespace bench {
namespace {

// 16 cameras on a circle of radius 1 m looking at its centre, 22.5 deg apart.
Trajectory ring(std::size_t n = 16) {
  Trajectory t;
  for (std::size_t i = 0; i < n; ++i) {
    const double a = 2 * M_PI * static_cast<double>(i) / static_cast<double>(n);
    const Vec3 c(std::cos(a), std::sin(a), 0.2);
    const Vec3 z = (-c).normalized(), x = Vec3::UnitZ().cross(z).normalized(), y = z.cross(x);
    Mat3 R;
    R << x, y, z;
    t.push(static_cast<double>(i), makePose(R, c));
  }
  return t;
}

// The estimate: the truth in another frame and scale, with position noise and a small turn per pose.
Trajectory noisy(const Trajectory& gt, double sigma_m, double turn_deg, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> N(0, 1);
  Sim3 S;
  S.R = Eigen::AngleAxisd(0.4, Vec3(1, -2, 0.5).normalized()).toRotationMatrix();
  S.t = Vec3(3, 1, -2);
  S.s = 0.3;
  Trajectory e;
  for (std::size_t i = 0; i < gt.size(); ++i) {
    Pose p = gt.poses[i];
    p.block<3, 1>(0, 3) += sigma_m * Vec3(N(rng), N(rng), N(rng));
    p.block<3, 3>(0, 0) =
        p.block<3, 3>(0, 0) * Eigen::AngleAxisd(turn_deg * M_PI / 180, Vec3(N(rng), N(rng), N(rng)).normalized()).toRotationMatrix();
    e.push(gt.stamps[i], S.apply(p));
  }
  return e;
}

Trajectory firstOf(const Trajectory& t, std::size_t k) {
  Trajectory out;
  for (std::size_t i = 0; i < k; ++i) out.push(t.stamps[i], t.poses[i]);
  return out;
}

TEST(Partial, ThreeOfSixteenViewsIsPartialSixteenIsNot) {
  const Trajectory gt = ring();
  const Trajectory est = noisy(gt, 0.003, 0.2, 1);
  EvalOptions o;
  const EvalResult all = evaluate(gt, est, o);
  EXPECT_TRUE(all.support.partial_reason.empty()) << all.support.partial_reason;
  EXPECT_EQ(all.support.poses, 16u);
  EXPECT_EQ(all.support.dof, 7);
  ASSERT_TRUE(all.support.rotation_sd_deg);
  EXPECT_LT(*all.support.rotation_sd_deg, 0.5);

  // 3 of 16 registered: the Sim(3) fits them almost exactly, whatever they were.
  const EvalResult three = evaluate(gt, firstOf(est, 3), o);
  EXPECT_NE(three.support.partial_reason.find("fitted to 3 poses"), std::string::npos) << three.support.partial_reason;
  EXPECT_NE(three.support.partial_reason.find("7 degrees of freedom"), std::string::npos);
  EXPECT_LT(three.ape_translation.rmse, all.ape_translation.rmse);  // why it must not count: the fit hides the error
  EXPECT_NEAR(three.registered_fraction, 3.0 / 16, 1e-12);

  // The bound is the alignment's degrees of freedom: 7 poses for sim3, 6 for se3.
  EXPECT_TRUE(evaluate(gt, firstOf(est, 7), o).support.partial_reason.empty());
  EXPECT_FALSE(evaluate(gt, firstOf(est, 6), o).support.partial_reason.empty());
  o.alignment = Alignment::Se3;
  Trajectory metric;  // se3 cannot fit the estimate's 0.3 scale: the truth itself, in metres
  for (std::size_t i = 0; i < gt.size(); ++i) metric.push(gt.stamps[i], gt.poses[i]);
  EXPECT_TRUE(evaluate(gt, firstOf(metric, 6), o).support.partial_reason.empty());
  EXPECT_NE(evaluate(gt, firstOf(metric, 5), o).support.partial_reason.find("se3 alignment (6 degrees of freedom) was fitted to 5 poses"),
            std::string::npos);
  // No alignment: nothing fitted, nothing partial (the registered share still says 3 of 16).
  o.alignment = Alignment::None;
  EXPECT_TRUE(evaluate(gt, firstOf(metric, 3), o).support.partial_reason.empty());
}

TEST(Partial, ClusteredPosesAreAbsorbedByTheScale) {
  // 40 poses within a few millimetres of one point (a camera that hardly moved), estimated with
  // 2 mm of noise: a Sim(3) shrinks the estimate onto them (regression dilution), and the ATE is
  // their spread, not the error.
  Trajectory gt, est;
  std::mt19937 rng(3);
  std::normal_distribution<double> N(0, 1);
  for (int i = 0; i < 40; ++i) {
    const Vec3 p = 0.004 * Vec3(N(rng), N(rng), N(rng));
    gt.push(i, makePose(Mat3::Identity(), p));
    est.push(i, makePose(Mat3::Identity(), p + 0.002 * Vec3(N(rng), N(rng), N(rng))));
  }
  const EvalResult r = evaluate(gt, est, EvalOptions());
  ASSERT_TRUE(r.support.scale_dilution);
  EXPECT_GT(*r.support.scale_dilution, 0.1);
  EXPECT_LT(r.alignment.s, 0.9);  // the fit shrank the estimate: what the rule is about
  EXPECT_NE(r.support.partial_reason.find("regression dilution"), std::string::npos) << r.support.partial_reason;
  EXPECT_GT(*r.support.rotation_sd_deg, kMaxAlignRotationSdDeg);
  // Without a scale there is nothing to shrink: se3 keeps the ATE the error's, only warns of the rotation.
  EvalOptions se3;
  se3.alignment = Alignment::Se3;
  const EvalResult rigid = evaluate(gt, est, se3);
  EXPECT_TRUE(rigid.support.partial_reason.empty()) << rigid.support.partial_reason;
  EXPECT_FALSE(rigid.support.scale_dilution);

  // The same camera moving over a metre: the same noise now fixes scale and rotation.
  Trajectory gt2, est2;
  for (int i = 0; i < 40; ++i) {
    const Vec3 p(0.03 * i, 0.5 * std::sin(0.2 * i), 0.2 * std::cos(0.3 * i));
    gt2.push(i, makePose(Mat3::Identity(), p));
    est2.push(i, makePose(Mat3::Identity(), p + 0.002 * Vec3(N(rng), N(rng), N(rng))));
  }
  const EvalResult r2 = evaluate(gt2, est2, EvalOptions());
  EXPECT_TRUE(r2.support.partial_reason.empty()) << r2.support.partial_reason;
  EXPECT_TRUE(r2.support.rotation_warning.empty()) << r2.support.rotation_warning;
  EXPECT_LT(*r2.support.scale_dilution, 1e-4);
  EXPECT_LT(*r2.support.rotation_sd_deg, 0.1);
}

TEST(Partial, ANearlyStraightPathWarnsOfItsRotationAndKeepsItsAte) {
  // 30 poses along 3 m with 2 cm of sideways wander (above the collinear rule's 1e-3 share) and
  // 1 cm of error: the turn about the path is left to the noise; the position errors are not.
  Trajectory gt, est;
  std::mt19937 rng(5);
  std::normal_distribution<double> N(0, 1);
  for (int i = 0; i < 30; ++i) {
    const Vec3 p(0.1 * i, 0.02 * std::sin(0.7 * i), 0.02 * std::cos(1.1 * i));
    gt.push(i, makePose(Mat3::Identity(), p));
    est.push(i, makePose(Mat3::Identity(), p + 0.01 * Vec3(N(rng), N(rng), N(rng))));
  }
  const EvalResult r = evaluate(gt, est, EvalOptions());
  EXPECT_FALSE(r.collinear_axis);
  EXPECT_TRUE(r.support.partial_reason.empty()) << r.support.partial_reason;
  ASSERT_GT(*r.support.rotation_sd_deg, kMaxAlignRotationSdDeg);
  // Said once: in the rotation warning when the absolute rotation errors are large, else on its own.
  const std::string said = r.rotation_warning + r.support.rotation_warning;
  EXPECT_NE(said.find("determine its rotation only to"), std::string::npos) << said;
  EXPECT_EQ(said.find("slow or constant"), std::string::npos) << said;
  EXPECT_NEAR(r.ape_translation.rmse, 0.01 * std::sqrt(3.0 * (90 - 7) / 90), 0.004);  // the error's, less the fit's 7 of 90
}

TEST(Partial, TheRotationUncertaintyIsTheFitsOwnScatter) {
  // The reported standard deviation predicts how far the fitted rotation falls from the truth:
  // over 400 noisy draws of a thin arc, the rms of the fitted rotation's error about the arc's
  // long axis is within 15 % of the mean predicted value.
  Trajectory gt;
  for (int i = 0; i < 12; ++i) {
    const double a = -0.3 + 0.6 * i / 11.0;
    gt.push(i, makePose(Mat3::Identity(), Vec3(5 * std::sin(a), 5 * std::cos(a), 0.05 * (i % 3))));
  }
  std::mt19937 rng(7);
  std::normal_distribution<double> N(0, 1);
  double sum_sq = 0, predicted = 0;
  const int draws = 400;
  for (int k = 0; k < draws; ++k) {
    Eigen::Matrix3Xd x = gt.positions(), y = gt.positions();
    for (int i = 0; i < x.cols(); ++i) x.col(i) += 0.01 * Vec3(N(rng), N(rng), N(rng));
    const Sim3 S = umeyamaAlignment(x, y, false);
    Eigen::Matrix3Xd fitted(3, x.cols());
    for (int i = 0; i < x.cols(); ++i) fitted.col(i) = S.apply(Vec3(x.col(i)));
    const AlignmentSupport s = alignmentSupport(fitted, y, 6, false, "se3", RotationFrom::Positions);
    predicted += *s.rotation_sd_deg;
    // The error about the worst-determined axis: the arc's long axis (x).
    const Eigen::AngleAxisd aa(S.R);
    const double about_x = aa.angle() * aa.axis().x() * 180 / M_PI;
    sum_sq += about_x * about_x;
  }
  const double rms = std::sqrt(sum_sq / draws), mean_pred = predicted / draws;
  EXPECT_NEAR(rms / mean_pred, 1.0, 0.15) << "rms " << rms << " predicted " << mean_pred;
}

TEST(Partial, TheRotationWarningBlamesTheAlignmentWhenItIsUnderDetermined) {
  const Trajectory gt = ring();
  // Orientations exact, positions 8 mm off: 3 neighbouring views (nearly on a line across the
  // ring) leave the turn about that line to the noise, so every orientation comes out turned by
  // degrees against relative errors of none. Not slow or constant: the fit is free.
  const Trajectory est = noisy(gt, 0.008, 0.0, 2);
  const EvalResult r = evaluate(gt, firstOf(est, 3), EvalOptions());
  ASSERT_FALSE(r.support.partial_reason.empty());
  ASSERT_FALSE(r.rotation_warning.empty()) << "APE rotation " << r.ape_rotation_deg.mean << " RPE " << r.rpe_rotation_deg->mean;
  EXPECT_EQ(r.rotation_warning.find("slow or constant"), std::string::npos) << r.rotation_warning;
  EXPECT_NE(r.rotation_warning.find("the alignment is not determined"), std::string::npos) << r.rotation_warning;
  // The collinear ground truth keeps its turn from the orientations: many poses on a line are not partial.
  Trajectory line, line_est;
  for (int i = 0; i < 30; ++i) {
    line.push(i, makePose(Mat3::Identity(), Vec3(0.1 * i, 0, 0)));
    line_est.push(i, makePose(Mat3::Identity(), Vec3(0.1 * i + 0.001 * ((i * 7) % 3 - 1), 0.001 * ((i * 5) % 3 - 1), 0)));
  }
  const EvalResult l = evaluate(line, line_est, EvalOptions());
  ASSERT_TRUE(l.collinear_axis);
  EXPECT_TRUE(l.support.partial_reason.empty()) << l.support.partial_reason;
}

TEST(Partial, CompletenessIsOnByDefaultAndLeftOutWithoutStamps) {
  const Trajectory gt = ring();
  const EvalResult r = evaluate(gt, firstOf(noisy(gt, 0.001, 0.1, 4), 3), EvalOptions());
  ASSERT_TRUE(r.complete);  // the score that counts the 13 lost views, without asking
  EXPECT_EQ(r.complete->filled, 13u);
  EXPECT_GT(r.complete->ate_rmse, 0.3);  // lost views filled with the nearest registered one: far off on a 1 m ring
  Trajectory a = gt, b = noisy(gt, 0.001, 0.1, 4);
  a.stamps.clear();
  b.stamps.clear();
  EvalOptions o;
  o.association = AssociationMode::Index;
  const EvalResult n = evaluate(a, b, o);
  EXPECT_FALSE(n.complete);
  EXPECT_NE(n.completeness_left_out.find("needs stamps"), std::string::npos) << n.completeness_left_out;
}

}  // namespace
}  // namespace bench
