// bench report: tables on a results fixture (numbers, layout, LaTeX), statistics against known
// values (bootstrap reproducible from its seed, Wilcoxon on a textbook example).
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "src/report/report.h"
#include "src/util/text.h"
#include "src/report/statistics.h"
#include "src/report/summary.h"

namespace bench {
namespace {

TEST(Statistics, BootstrapIsReproducibleAndBracketsTheMean) {
  const std::vector<double> v = {1.0, 2.0, 3.0, 4.0, 10.0, 2.5, 3.7, 1.2, 6.1, 0.4, 5.5, 2.2};
  const Interval a = bootstrapMeanCI(v, 42), b = bootstrapMeanCI(v, 42), c = bootstrapMeanCI(v, 43);
  EXPECT_EQ(a.lo, b.lo);
  EXPECT_EQ(a.hi, b.hi);
  EXPECT_NE(a.lo, c.lo);
  const double mean = 41.8 / 12;
  EXPECT_LT(a.lo, mean);
  EXPECT_GT(a.hi, mean);
  EXPECT_GE(a.lo, 0.4);
  EXPECT_LE(a.hi, 10.0);
}

// Against the textbook: for a large sample the percentile bootstrap of the mean is the normal
// interval mean ± z s / sqrt(n) (s the sample's own spread, as the resampling sees it), its width
// falls as 1 / sqrt(n), and the confidence level sets z.
TEST(Statistics, BootstrapMatchesTheNormalIntervalAndShrinksWithN) {
  std::mt19937_64 rng(11);
  std::normal_distribution<double> N(5.0, 2.0);
  std::vector<double> big(400);
  for (double& x : big) x = N(rng);
  auto normal = [](const std::vector<double>& v, double z) {
    double m = 0, ss = 0;
    for (double x : v) m += x;
    m /= static_cast<double>(v.size());
    for (double x : v) ss += (x - m) * (x - m);
    const double se = std::sqrt(ss / static_cast<double>(v.size())) / std::sqrt(static_cast<double>(v.size()));
    return Interval{m - z * se, m + z * se};
  };
  const Interval b95 = bootstrapMeanCI(big, 7), n95 = normal(big, 1.959964);
  const double half = (n95.hi - n95.lo) / 2;
  EXPECT_NEAR(b95.lo, n95.lo, 0.06 * half);
  EXPECT_NEAR(b95.hi, n95.hi, 0.06 * half);
  const Interval b50 = bootstrapMeanCI(big, 7, 10000, 0.5), n50 = normal(big, 0.674490);
  EXPECT_NEAR(b50.lo, n50.lo, 0.06 * half);
  EXPECT_NEAR(b50.hi, n50.hi, 0.06 * half);
  // A quarter of the sample: twice the width.
  const std::vector<double> quarter(big.begin(), big.begin() + 100);
  const Interval q = bootstrapMeanCI(quarter, 7);
  const Interval nq = normal(quarter, 1.959964);
  EXPECT_NEAR((q.hi - q.lo) / (b95.hi - b95.lo), (nq.hi - nq.lo) / (n95.hi - n95.lo), 0.1);
  EXPECT_NEAR((q.hi - q.lo) / (b95.hi - b95.lo), 2.0, 0.3);
  // Two values: the resampled means are a, (a+b)/2, b with 1/4, 1/2, 1/4: the 95 % interval is [a, b].
  const Interval two = bootstrapMeanCI({1.0, 3.0}, 3);
  EXPECT_DOUBLE_EQ(two.lo, 1.0);
  EXPECT_DOUBLE_EQ(two.hi, 3.0);
  // And at 40 %: the middle value only.
  const Interval two40 = bootstrapMeanCI({1.0, 3.0}, 3, 10000, 0.4);
  EXPECT_DOUBLE_EQ(two40.lo, 2.0);
  EXPECT_DOUBLE_EQ(two40.hi, 2.0);
}

TEST(Statistics, WilcoxonTextbookExample) {
  // The classic 10-pair example (one zero difference dropped, one tie): W+ = 27, W- = 18,
  // two-sided p = 0.635 with the normal approximation and continuity correction.
  const std::vector<double> x = {125, 115, 130, 140, 140, 115, 140, 125, 140, 135};
  const std::vector<double> y = {110, 122, 125, 120, 140, 124, 123, 137, 135, 145};
  const WilcoxonResult w = wilcoxonSignedRank(x, y);
  EXPECT_EQ(w.n, 9u);
  EXPECT_DOUBLE_EQ(w.w_plus, 27);
  EXPECT_DOUBLE_EQ(w.w_minus, 18);
  EXPECT_FALSE(w.exact);
  EXPECT_NEAR(w.p_value, 0.635, 0.001);
  EXPECT_NEAR(w.effect, 9.0 / 45.0, 1e-12);
}

TEST(Statistics, WilcoxonExactSmallSample) {
  // Five positive differences without ties: the exact two-sided p is 2 / 2^5.
  const WilcoxonResult w = wilcoxonSignedRank({1.1, 2.2, 3.3, 4.4, 5.5}, {1, 2, 3, 4, 5});
  EXPECT_TRUE(w.exact);
  EXPECT_DOUBLE_EQ(w.p_value, 0.0625);
  EXPECT_DOUBLE_EQ(w.effect, 1.0);
}

nlohmann::json metric(std::vector<double> v) {
  double m = 0;
  for (double x : v) m += x;
  m /= static_cast<double>(v.size());
  double s = 0;
  for (double x : v) s += (x - m) * (x - m);
  s = v.size() > 1 ? std::sqrt(s / static_cast<double>(v.size() - 1)) : 0;
  return {{"mean", m}, {"std", s}, {"n", v.size()}, {"values", v}};
}

nlohmann::json fixture() {
  nlohmann::json s = {{"run_dir", "fixture"}, {"datasets", {"A", "B"}}, {"pipelines", {"sfm", "colmap"}}, {"rows", nlohmann::json::array()}};
  auto row = [&](const char* d, const char* p, double ate, double last, double pw, double t, bool ok = true) {
    nlohmann::json r = {{"dataset", d}, {"pipeline", p}, {"runs", 2}, {"ok", ok ? 2 : 0}, {"failures", nlohmann::json::array()}};
    r["metrics"] = nlohmann::json::object();
    if (ok) {
      r["metrics"]["ate_rmse"] = metric({ate, ate * 1.1});
      r["metrics"]["last_translation"] = metric({last, last});
      r["metrics"]["pairwise_translation"] = metric({pw, pw});
      r["metrics"]["wall_time"] = metric({t, t});
    }
    s["rows"].push_back(r);
  };
  row("A", "sfm", 0.010, 0.02, 0.01, 10);
  row("A", "colmap", 0.020, 0.04, 0.02, 100);
  row("B", "sfm", 0.030, 0.06, 0.03, 20);
  row("B", "colmap", 0, 0, 0, 0, false);
  return s;
}

TEST(Report, MarkdownTablesRelativeTableAndFailures) {
  ReportOptions o;
  o.model.reference = "colmap";
  const std::string md = renderReport(fixture(), o);
  EXPECT_NE(md.find("## ATE rmse (m)"), std::string::npos) << md;
  EXPECT_NE(md.find("| A | **0.0105 ± 0.0007 [0.0100, 0.0110]** | 0.0210 ± 0.0014 [0.0200, 0.0220] |"), std::string::npos) << md;
  EXPECT_NE(md.find("| B | **0.0315 ± 0.0021 [0.0300, 0.0330]** | FAILED |"), std::string::npos) << md;  // a failed cell is never a number
  EXPECT_NE(md.find("## Relative to colmap: sfm"), std::string::npos);
  EXPECT_NE(md.find("| A | -0.9000 | -0.5000 | -0.5000 |"), std::string::npos) << md;
  EXPECT_NE(md.find("| B | FAILED | FAILED | FAILED |"), std::string::npos) << md;
  EXPECT_NE(md.find("| **mean** | -0.9000 | -0.5000 | -0.5000 |"), std::string::npos) << md;
}

TEST(Report, LatexUsesBooktabsAndMarksTheBest) {
  ReportOptions o;
  o.format = ReportFormat::Latex;
  const std::string tex = renderReport(fixture(), o);
  EXPECT_NE(tex.find("\\toprule"), std::string::npos);
  EXPECT_NE(tex.find("\\midrule"), std::string::npos);
  EXPECT_NE(tex.find("\\bottomrule"), std::string::npos);
  EXPECT_NE(tex.find("A & \\textbf{0.0105 $\\pm$ 0.0007} & 0.0210 $\\pm$ 0.0014 \\\\"), std::string::npos) << tex;
  EXPECT_NE(tex.find("\\textit{failed}"), std::string::npos);
  const nlohmann::json j = nlohmann::json::parse(renderReport(fixture(), ReportOptions{ReportFormat::Json, {}}));
  EXPECT_EQ(j["tables"][0]["rows"][1]["cells"]["colmap"], "failed");
  EXPECT_TRUE(j["tables"][0]["rows"][0]["cells"]["sfm"].contains("ci95"));
}

// A diverged cell keeps its numbers, is marked in every format and is never the best of its row.
TEST(Report, DivergedCellsAreMarkedEverywhereAndNeverBest) {
  nlohmann::json s = fixture();
  for (auto& r : s["rows"]) {
    if (r["dataset"] == "A" && r["pipeline"] == "sfm")
      r["diverged"] = {{{"repeat", 1}, {"reason", "the orientation error (rmse 61 deg) is above 30 deg"}}};
    if (r["dataset"] == "B" && r["pipeline"] == "colmap") r["failures"] = {{{"repeat", 0}, {"error", "exited with code 3"}}};
  }
  ReportOptions o;
  const std::string md = renderReport(s, o);
  EXPECT_NE(md.find("| A | 0.0105 ± 0.0007 [0.0100, 0.0110] (DIVERGED) ‡ | **0.0210 ± 0.0014 [0.0200, 0.0220]** |"), std::string::npos) << md;
  EXPECT_NE(md.find("- A / sfm: diverged"), std::string::npos) << md;  // the unranked cell says why
  EXPECT_NE(md.find("- A / sfm diverged #1: the orientation error (rmse 61 deg) is above 30 deg"), std::string::npos) << md;
  EXPECT_NE(md.find("- B / colmap failed #0: exited with code 3"), std::string::npos) << md;
  EXPECT_EQ(md.find("## Last-pose yaw error"), std::string::npos) << "a table without a figure";
  o.format = ReportFormat::Latex;
  const std::string tex = renderReport(s, o);
  EXPECT_NE(tex.find("A & 0.0105 $\\pm$ 0.0007$^\\dagger$$^\\ddagger$ & \\textbf{0.0210 $\\pm$ 0.0014} \\\\"), std::string::npos) << tex;
  EXPECT_NE(tex.find("$^\\dagger$ diverged"), std::string::npos);
  o.format = ReportFormat::Csv;
  const std::string csv = renderReport(s, o);
  EXPECT_NE(
      csv.find("dataset,sfm,sfm_std,sfm_status,sfm_n,sfm_ok,sfm_runs,sfm_registered,sfm_frames_registered,sfm_frames_expected,sfm_ranked,sfm_why,"
               "colmap,colmap_std,colmap_status"),
      std::string::npos)
      << csv;
  EXPECT_NE(csv.find("A,0.0105,0.000707107,diverged,2,2,2,,,,no,diverged,0.021,0.00141421,ok,2,2,2,,,,yes,"), std::string::npos) << csv;
  EXPECT_NE(csv.find("B,0.0315,0.00212132,ok,2,2,2,,,,yes,,,,failed,,0,"), std::string::npos) << csv;
  o.format = ReportFormat::Json;
  const nlohmann::json j = nlohmann::json::parse(renderReport(s, o));
  EXPECT_FALSE(j["tables"][0]["rows"][0]["cells"]["sfm"]["best"].get<bool>());
  EXPECT_NE(j["tables"][0]["rows"][0]["cells"]["sfm"]["diverged"].get<std::string>().find("61 deg"), std::string::npos);
}

// #45: the interval a report prints for a cell of several repeats is the bootstrap interval of
// its values (seed 1), strictly inside their range once there are three or more (a 2-value cell's
// percentile interval is always [min, max], which would not tell a right quantile from a wrong one).
TEST(Report, ConfidenceIntervalsOfThreeOrMoreRepeats) {
  nlohmann::json s = fixture();
  const std::vector<double> v = {0.010, 0.013, 0.011, 0.016};
  s["rows"][0]["metrics"]["ate_rmse"] = metric(v);
  s["rows"][0]["runs"] = s["rows"][0]["ok"] = 4;
  const Interval ci = bootstrapMeanCI(v, 1);
  EXPECT_GT(ci.lo, 0.010);
  EXPECT_LT(ci.hi, 0.016);
  EXPECT_LT(ci.lo, 0.0125);
  EXPECT_GT(ci.hi, 0.0125);
  const nlohmann::json j = nlohmann::json::parse(renderReport(s, ReportOptions{ReportFormat::Json, {}}));
  for (const auto& t : j["tables"])
    if (t["metric"] == "ate_rmse") {
      EXPECT_DOUBLE_EQ(t["rows"][0]["cells"]["sfm"]["ci95"][0].get<double>(), ci.lo);
      EXPECT_DOUBLE_EQ(t["rows"][0]["cells"]["sfm"]["ci95"][1].get<double>(), ci.hi);
      EXPECT_EQ(t["rows"][0]["cells"]["sfm"]["n"], 4);
    }
  const std::string md = renderReport(s, ReportOptions{});
  EXPECT_NE(md.find("[" + fixed(ci.lo, 4) + ", " + fixed(ci.hi, 4) + "]"), std::string::npos) << md;
}

// #45: a sweep's best is a combination that tracked: when every combination registered less than
// the break fraction (all within the margin of each other), none is the best of that dataset.
TEST(Report, ASweepsBestTrackedMostOfTheFrames) {
  nlohmann::json s = {{"run_dir", "sw"}, {"datasets", {"A"}}, {"pipelines", {"p[k=1]", "p[k=2]"}}, {"rows", nlohmann::json::array()}};
  for (int k = 1; k <= 2; ++k) {
    nlohmann::json r = {
        {"dataset", "A"}, {"pipeline", "p[k=" + std::to_string(k) + "]"}, {"runs", 1}, {"ok", 1}, {"failures", nlohmann::json::array()}};
    r["metrics"] = {{"ate_rmse", metric({0.01 * k})}, {"registered", metric({0.60 + 0.02 * k})}};
    r["sweep"] = {{"base", "p"}, {"params", {{"k", k}}}};
    s["rows"].push_back(r);
  }
  nlohmann::json j = nlohmann::json::parse(renderReport(s, ReportOptions{ReportFormat::Json, {}}));
  EXPECT_EQ(j["sweeps"][0]["best"]["A"], "none succeeded") << j["sweeps"].dump(1);
  // Above the break fraction, the lower ATE is the best.
  for (auto& r : s["rows"]) r["metrics"]["registered"] = metric({0.95});
  j = nlohmann::json::parse(renderReport(s, ReportOptions{ReportFormat::Json, {}}));
  EXPECT_EQ(j["sweeps"][0]["best"]["A"], "p[k=1]");
}

// #41/#45: a cell that registered far less than the best of its row is never the best, however
// low its error, and says why; within the margin it competes as before.
TEST(Report, ACellThatRegisteredLessIsNeverTheBest) {
  nlohmann::json s = fixture();
  auto share = [&](std::size_t row, double f, long expected) {
    s["rows"][row]["metrics"]["registered"] = metric({f, f});
    s["rows"][row]["frames"] = {{"expected", expected}, {"registered", {std::lround(f * expected), std::lround(f * expected)}}};
  };
  share(0, 3.0 / 16, 16);   // A / sfm: the lower ATE, 3 of 16 views
  share(1, 13.0 / 16, 16);  // A / colmap: 13 of 16
  const nlohmann::json j = nlohmann::json::parse(renderReport(s, ReportOptions{ReportFormat::Json, {}}));
  for (const auto& t : j["tables"]) {
    if (t["metric"] != "ate_rmse") continue;
    const auto& a = t["rows"][0]["cells"];
    EXPECT_FALSE(a["sfm"]["best"].get<bool>());
    EXPECT_FALSE(a["sfm"]["ranked"].get<bool>());
    EXPECT_NE(a["sfm"]["not_ranked"].get<std::string>().find("registered 3/16 (0.188) against the best 0.812 (margin 0.05)"), std::string::npos)
        << a["sfm"];
    EXPECT_TRUE(a["colmap"]["best"].get<bool>());
    EXPECT_EQ(a["colmap"]["completeness"], "13/16");
  }
  // 15 of 16 against 16 of 16: a view less, within 0.0625 > 0.05: still left out; a margin of 0.1 takes it in.
  share(0, 15.0 / 16, 16);
  share(1, 1.0, 16);
  ReportOptions o{ReportFormat::Json, {}};
  EXPECT_FALSE(nlohmann::json::parse(renderReport(s, o))["tables"][0]["rows"][0]["cells"]["sfm"]["ranked"].get<bool>());
  o.model.registered_margin = 0.1;
  const nlohmann::json wide = nlohmann::json::parse(renderReport(s, o));
  EXPECT_TRUE(wide["tables"][0]["rows"][0]["cells"]["sfm"]["ranked"].get<bool>());
  EXPECT_TRUE(wide["tables"][0]["rows"][0]["cells"]["sfm"]["best"].get<bool>());  // last_translation: sfm 0.02 < 0.04
}

// #45: the relative table's Wilcoxon test pairs each dataset's pipeline with the reference (not
// with itself): its W+ and W- are those of the two pipelines' ATEs on the comparable datasets.
TEST(Report, TheWilcoxonTestPairsThePipelineWithTheReference) {
  nlohmann::json s = {{"run_dir", "w"}, {"datasets", {"A", "B", "C", "D"}}, {"pipelines", {"ref", "new"}}, {"rows", nlohmann::json::array()}};
  const std::vector<double> ref_ate = {0.010, 0.020, 0.030, 0.040}, new_ate = {0.012, 0.019, 0.036, 0.047};
  const char* names[] = {"A", "B", "C", "D"};
  for (int i = 0; i < 4; ++i)
    for (const auto& [p, v] :
         {std::pair<const char*, double>{"ref", ref_ate[static_cast<std::size_t>(i)]}, {"new", new_ate[static_cast<std::size_t>(i)]}}) {
      nlohmann::json r = {{"dataset", names[i]}, {"pipeline", p}, {"runs", 1}, {"ok", 1}, {"failures", nlohmann::json::array()}};
      r["metrics"] = {
          {"ate_rmse", metric({v})}, {"wall_time", metric({1.0})}, {"last_translation", metric({v})}, {"pairwise_translation", metric({v})}};
      s["rows"].push_back(r);
    }
  ReportOptions o{ReportFormat::Json, {}};
  o.model.reference = "ref";
  const nlohmann::json j = nlohmann::json::parse(renderReport(s, o));
  const auto& w = j["relative"][0]["wilcoxon_ate"];
  const WilcoxonResult want = wilcoxonSignedRank(new_ate, ref_ate);
  EXPECT_EQ(w["pairs"], 4);
  EXPECT_DOUBLE_EQ(w["w_plus"].get<double>(), want.w_plus);
  EXPECT_DOUBLE_EQ(w["w_minus"].get<double>(), want.w_minus);
  EXPECT_DOUBLE_EQ(w["w_plus"].get<double>(), 9.0);  // three worse (ranks 2, 3, 4), one better (rank 1)
  EXPECT_DOUBLE_EQ(w["w_minus"].get<double>(), 1.0);
  EXPECT_EQ(w["n"], 4);
}

// One status for a cell in every table: a partial failure is never hidden by a divergence.
TEST(Report, CellStatusCountsFailedAndDivergedRepeats) {
  nlohmann::json row = {{"ok", 2}, {"runs", 2}, {"failures", nlohmann::json::array()}, {"diverged", nlohmann::json::array()}};
  EXPECT_EQ(cellStatus(row), "ok");
  row["ok"] = 0;
  EXPECT_EQ(cellStatus(row), "FAILED");
  row["ok"] = 1;
  row["runs"] = 3;
  EXPECT_EQ(cellStatus(row), "2 FAILED");
  row["diverged"] = {{{"repeat", 0}, {"reason", "r"}}};
  EXPECT_EQ(cellStatus(row), "2 FAILED, 1 DIVERGED");
  row["runs"] = 1;
  EXPECT_EQ(cellStatus(row), "1 DIVERGED");
}

}  // namespace
}  // namespace bench
