// The evaluator against the reference figures in ../shared/eval-reference/README.md.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <string>

#include "src/core/evaluate.h"
#include "src/io/trajectory_io.h"
#include "tests/test_paths.h"

namespace bench {
namespace {

std::string ref(const std::string& name) { return sharedDir() + "/eval-reference/" + name; }

// Without ../shared the real tools' figures cannot be checked: the skip says what and how to get
// it (the independent evaluator, ctest reference_figures, checks every figure on generated pairs).
#define SKIP_WITHOUT_REFERENCE()                                                                                                             \
  if (!std::filesystem::exists(ref("README.md")))                                                                                            \
  GTEST_SKIP() << "../shared/eval-reference (real pairs with the figures evo, TUM's evaluate_ate.py and the KITTI devkit print) is absent: " \
                  "set BENCH_SHARED_DIR to a copy of it; reference_figures checked the independent evaluator's instead"

// Printed figures carry a limited number of digits: the tolerance is the larger of 1e-6
// relative and half a unit of the last printed digit. Of the 79 figures below, 55 are held to
// 1e-6 relative (evo's positions and scales: 9-10 significant digits); 22 to their last digit
// (evo's rotation figures, 6 significant digits: at most 8e-6 relative; TUM evaluate_ate.py, 6
// decimals of a metre; the KITTI devkit, 4 significant digits: at most 2e-4 relative); a figure
// printed without decimals (the scale 1 of se3 and of no alignment) exactly. README.md says so.
void expectFigure(double got, const std::string& printed, const char* what) {
  const double want = std::stod(printed);
  const auto dot = printed.find('.');
  if (dot == std::string::npos) {
    EXPECT_EQ(got, want) << what;
    return;
  }
  const int decimals = static_cast<int>(printed.size() - dot - 1);
  const double tol = std::max(1e-6 * std::abs(want), 0.5 * std::pow(10.0, -decimals));
  EXPECT_NEAR(got, want, tol) << what;
}

struct Case {
  Alignment align = Alignment::Sim3;
  long n_to_align = -1;
  RpeOptions rpe;
};

EvalResult run(const Trajectory& gt, const Trajectory& est, const Case& c, AssociationMode m = AssociationMode::Evo, double max_diff = 0.01) {
  EvalOptions o;
  o.alignment = c.align;
  o.n_to_align = c.n_to_align;
  o.association = m;
  o.max_diff = max_diff;
  o.rpe = c.rpe;
  return evaluate(gt, est, o);
}

void expectRow(const EvalResult& r, std::size_t matched, const char* scale, const char* rmse, const char* mean, const char* median, const char* std,
               const char* max, const char* rot_rmse, const char* last_t, const char* last_r, const char* rpe_t, const char* rpe_r,
               std::size_t pairs) {
  EXPECT_EQ(r.matched, matched);
  expectFigure(r.alignment.s, scale, "scale");
  expectFigure(r.ape_translation.rmse, rmse, "APE rmse");
  if (mean) {
    expectFigure(r.ape_translation.mean, mean, "APE mean");
    expectFigure(r.ape_translation.median, median, "APE median");
    expectFigure(r.ape_translation.std, std, "APE std");
    expectFigure(r.ape_translation.max, max, "APE max");
    expectFigure(r.ape_rotation_deg.rmse, rot_rmse, "APE rotation rmse");
    expectFigure(r.last_translation, last_t, "last pose translation");
    expectFigure(r.last_rotation_deg, last_r, "last pose rotation");
  }
  ASSERT_TRUE(r.rpe_translation.has_value());
  expectFigure(r.rpe_translation->rmse, rpe_t, "RPE translation rmse");
  expectFigure(r.rpe_rotation_deg->rmse, rpe_r, "RPE rotation rmse");
  EXPECT_EQ(r.rpe_pairs, pairs);
}

class Fr2Desk : public ::testing::Test {
 protected:
  void SetUp() override {
    SKIP_WITHOUT_REFERENCE();
    gt = readTum(ref("fr2_desk_groundtruth.txt"));
    est = readTum(ref("fr2_desk_ORB.txt"));
  }
  Trajectory gt, est;
};

TEST_F(Fr2Desk, Sim3) {
  expectRow(run(gt, est, {}), 2174, "0.9969698308", "0.006123163", "0.005586197", "0.005305225", "0.002507494", "0.021476786", "0.989036",
            "0.0061299", "1.22426", "0.003485017", "0.280519", 2173);
}
TEST_F(Fr2Desk, Se3) {
  Case c;
  c.align = Alignment::Se3;
  expectRow(run(gt, est, c), 2174, "1", "0.008118978", "0.007491777", "0.007414630", "0.003129070", "0.024299594", "0.989036", "0.0107168", "1.22426",
            "0.003490321", "0.280519", 2173);
}
TEST_F(Fr2Desk, NoAlignment) {
  Case c;
  c.align = Alignment::None;
  expectRow(run(gt, est, c), 2174, "1", "3.173993542", "2.949693888", "2.594642465", "1.171981644", "5.066735062", "132.478584", "2.1653501",
            "131.55321", "0.003490321", "0.280519", 2173);
}
TEST_F(Fr2Desk, Sim3FirstHundred) {
  Case c;
  c.n_to_align = 100;
  expectRow(run(gt, est, c), 2174, "0.9950330073", "0.043702752", "0.035913529", "0.032352082", "0.024902789", "0.088479139", "1.901794", "0.0247834",
            "2.07730", "0.003483373", "0.280519", 2173);
}
TEST_F(Fr2Desk, Sim3RpeOneMetreAllPairs) {
  Case c;
  c.rpe.delta = 1.0;
  c.rpe.unit = DeltaUnit::Meters;
  c.rpe.all_pairs = true;
  expectRow(run(gt, est, c), 2174, "0.9969698308", "0.006123163", nullptr, nullptr, nullptr, nullptr, nullptr, nullptr, nullptr, "0.011526860",
            "0.597650", 1933);
}
TEST_F(Fr2Desk, TumModeGreedyOneToOne) {
  Case c;
  c.align = Alignment::Se3;
  const EvalResult r = run(gt, est, c, AssociationMode::Tum, 0.02);
  EXPECT_EQ(r.matched, 2223u);
  expectFigure(r.ape_translation.rmse, "0.008144", "rmse");
  expectFigure(r.ape_translation.mean, "0.007514", "mean");
  expectFigure(r.ape_translation.median, "0.007432", "median");
  expectFigure(r.ape_translation.std, "0.003140", "std");
  expectFigure(r.ape_translation.min, "0.000332", "min");
  expectFigure(r.ape_translation.max, "0.024329", "max");
  const EvalResult r10 = run(gt, est, c, AssociationMode::Tum, 0.01);
  EXPECT_EQ(r10.matched, 2174u);
  expectFigure(r10.ape_translation.rmse, "0.008119", "rmse at 0.01 s");
}

TEST(Kitti00, Sim3Rpe100mAllPairs) {
  SKIP_WITHOUT_REFERENCE();
  const Trajectory gt = readKitti(ref("KITTI_00_gt.txt"));
  const Trajectory est = readKitti(ref("KITTI_00_ORB.txt"));
  Case c;
  c.rpe.delta = 100;
  c.rpe.unit = DeltaUnit::Meters;
  c.rpe.all_pairs = true;
  const EvalResult r = run(gt, est, c, AssociationMode::Index);
  expectRow(r, 4541, "1.0046980765", "0.937709074", "0.872692632", "0.844691013", "0.343082901", "2.693499864", "0.756301", "1.2057105", "0.56547",
            "1.185949393", "0.898384", 4458);
}

TEST(Kitti00, DevkitSegments) {
  SKIP_WITHOUT_REFERENCE();
  const Trajectory gt = readKitti(ref("KITTI_00_gt.txt"), ref("KITTI_00_gt_times.txt"));
  const Trajectory est = readKitti(ref("KITTI_00_ORB.txt"));
  const SegmentErrors s = kittiSegmentErrors(gt, est);
  expectFigure(s.translation * 100.0, "0.6997", "translation %");
  expectFigure(s.rotation * 180.0 / M_PI, "0.002533", "rotation deg/m");
}

TEST(V102, EurocGroundTruthTumEstimate) {
  SKIP_WITHOUT_REFERENCE();
  const Trajectory gt = readEuroc(ref("V102_groundtruth.csv"));
  const Trajectory est = readTum(ref("V102.txt"));
  expectRow(run(gt, est, {}), 798, "0.9796982522", "0.083841388", "0.074841085", "0.071945179", "0.037791406", "0.226651792", "2.716771", "0.1445547",
            "0.65183", "0.014710655", "0.357616", 797);
}

}  // namespace
}  // namespace bench
