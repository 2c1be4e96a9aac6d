// The regression gate: catches an accuracy regression, a time regression and a newly failing run;
// lets changes within tolerance pass.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "src/report/compare.h"
#include "tests/test_paths.h"

namespace bench {
namespace {

nlohmann::json row(const std::string& d, const std::string& p, double ate, double wall, bool ok = true) {
  nlohmann::json r = {{"dataset", d}, {"pipeline", p}, {"runs", 1}, {"ok", ok ? 1 : 0}, {"failures", nlohmann::json::array()}};
  r["metrics"] = nlohmann::json::object();
  if (ok) {
    r["metrics"]["ate_rmse"] = {{"mean", ate}, {"std", 0}, {"n", 1}};
    r["metrics"]["wall_time"] = {{"mean", wall}, {"std", 0}, {"n", 1}};
    r["metrics"]["registered"] = {{"mean", 1.0}, {"std", 0}, {"n", 1}};
  } else {
    r["failures"].push_back({{"repeat", 0}, {"error", "killed by signal 11"}});
  }
  return r;
}

nlohmann::json summary(std::vector<nlohmann::json> rows) { return {{"rows", rows}}; }

TEST(Compare, CatchesAccuracyTimeAndNewFailures) {
  const auto base =
      summary({row("a", "sfm", 0.010, 100), row("b", "sfm", 0.020, 100), row("c", "sfm", 0.030, 100), row("d", "sfm", 0.01, 10, false)});
  const auto cur = summary({row("a", "sfm", 0.0105, 110),  // within 10 % / 25 %: fine
                            row("b", "sfm", 0.025, 100),   // 25 % worse ATE
                            row("c", "sfm", 0.030, 140),   // 40 % slower
                            row("d", "sfm", 0.01, 10)});   // fixed
  const CompareResult r = compareSummaries(base, cur, CompareOptions());
  EXPECT_EQ(r.regressions, 2);
  const std::string md = compareMarkdown(r, CompareOptions());
  EXPECT_NE(md.find("| b | sfm | ate_rmse | 0.02 | 0.025 | +25.0 % | **REGRESSION** |"), std::string::npos) << md;
  EXPECT_NE(md.find("| c | sfm | wall_time | 100 | 140 | +40.0 % | **REGRESSION** |"), std::string::npos) << md;
  EXPECT_NE(md.find("fixed: succeeds now"), std::string::npos);
  const CompareResult failing = compareSummaries(base, summary({row("a", "sfm", 0, 0, false)}), CompareOptions());
  EXPECT_EQ(failing.regressions, 3);  // a now fails, b and c are missing
  EXPECT_NE(compareMarkdown(failing, CompareOptions()).find("now failing: 0 of 1 repeats succeed (baseline: 1 of 1): killed by signal 11"),
            std::string::npos);
}

TEST(Compare, AGatedFigureThatVanishesIsARegression) {
  const auto base = summary({row("a", "sfm", 0.010, 100)});
  auto cur = summary({row("a", "sfm", 0.010, 100)});
  cur["rows"][0]["metrics"].erase("ate_rmse");  // the run succeeds but ATE is no longer measured
  const CompareResult r = compareSummaries(base, cur, CompareOptions());
  EXPECT_EQ(r.regressions, 1);
  EXPECT_NE(compareMarkdown(r, CompareOptions()).find("no longer measured"), std::string::npos) << compareMarkdown(r, CompareOptions());
}

TEST(Compare, AForeignSummaryIsAnErrorNamingTheRow) {
  auto s = summary({row("a", "sfm", 0.010, 100), row("b", "sfm", 0.010, 100)});
  s["rows"][1]["metrics"]["ate_rmse"]["mean"] = "small";
  const std::string d = scratchDir("compare-shape");
  std::ofstream(d + "/summary.json") << s.dump();
  const std::string e = errorOf([&] { loadSummary(d); });
  EXPECT_NE(e.find("summary.json: rows[1]: metric 'ate_rmse' needs numbers mean, std and n"), std::string::npos) << e;
  // A JSON file that is not a summary at all (a run's metrics.json, a list, rows that are not a
  // list): the file named, never a library's type error.
  for (const char* text : {R"({"status": "ok", "eval": {}})", "[1, 2]", R"({"rows": 5})", R"({"rows": {"a": 1}})"}) {
    std::ofstream(d + "/summary.json") << text;
    const std::string f = errorOf([&] { loadSummary(d); });
    EXPECT_NE(f.find("summary.json: not a summary (no rows)"), std::string::npos) << text << ": " << f;
  }
}

// #41: the gate sees what a cell lost — a repeat that newly fails (1 of 3) and a registered
// share that falls from 1.0 to 0.8 — with the figures, while an ATE that improved meanwhile hides neither.
TEST(Compare, ALostRepeatOrALostShareOfTheFramesIsARegression) {
  auto three = [](int ok, double share, double ate) {
    nlohmann::json r = row("ring", "sfm", ate, 10);
    r["runs"] = 3;
    r["ok"] = ok;
    r["metrics"]["registered"]["mean"] = share;
    const long n = std::lround(share * 16);
    r["frames"] = {{"expected", 16}, {"registered", std::vector<long>(static_cast<std::size_t>(ok), n)}};
    for (int k = ok; k < 3; ++k) r["failures"].push_back({{"repeat", k}, {"error", "only 2 matched poses"}});
    return r;
  };
  const auto base = summary({three(3, 1.0, 0.010)});
  const CompareResult lost_repeat = compareSummaries(base, summary({three(2, 1.0, 0.005)}), CompareOptions());
  EXPECT_EQ(lost_repeat.regressions, 1);
  EXPECT_NE(compareMarkdown(lost_repeat, CompareOptions()).find("now failing: 2 of 3 repeats succeed (baseline: 3 of 3): only 2 matched poses"),
            std::string::npos)
      << compareMarkdown(lost_repeat, CompareOptions());
  const CompareResult lost_share = compareSummaries(base, summary({three(3, 0.8125, 0.005)}), CompareOptions());
  EXPECT_EQ(lost_share.regressions, 1);
  EXPECT_NE(
      compareMarkdown(lost_share, CompareOptions())
          .find("| ring | sfm | registered | 1 | 0.8125 | -18.8 % | **REGRESSION**: registered share fell 1.000 -> 0.812 (16/16 -> 13/16 frames) |"),
      std::string::npos)
      << compareMarkdown(lost_share, CompareOptions());
  // Within the tolerance (one frame of 600 is 0.0017 < 0.01) it passes; a share that rose passes.
  auto seq = [](double share) {
    nlohmann::json r = row("seq", "rgbd", 0.01, 10);
    r["metrics"]["registered"]["mean"] = share;
    return r;
  };
  EXPECT_EQ(compareSummaries(summary({seq(1.0)}), summary({seq(599.0 / 600)}), CompareOptions()).regressions, 0);
  EXPECT_EQ(compareSummaries(summary({seq(0.9)}), summary({seq(1.0)}), CompareOptions()).regressions, 0);
  CompareOptions loose;
  loose.tol_registered = 0.25;
  EXPECT_EQ(compareSummaries(base, summary({three(3, 0.8125, 0.005)}), loose).regressions, 0);
}

// The default tolerances are what the docs say, at their bounds: accuracy 10 % (+9 % passes,
// +11 % and +15 % regress), time 25 % (+24 % passes, +26 % regresses).
TEST(Compare, TheDefaultTolerancesAreTenAndTwentyFivePercent) {
  const auto base = summary({row("a", "sfm", 0.100, 100)});
  for (const auto& [factor, regressed] : std::vector<std::pair<double, int>>{{1.09, 0}, {1.11, 1}, {1.15, 1}})
    EXPECT_EQ(compareSummaries(base, summary({row("a", "sfm", 0.100 * factor, 100)}), CompareOptions()).regressions, regressed) << factor;
  for (const auto& [factor, regressed] : std::vector<std::pair<double, int>>{{1.24, 0}, {1.26, 1}, {1.4, 1}})
    EXPECT_EQ(compareSummaries(base, summary({row("a", "sfm", 0.100, 100 * factor)}), CompareOptions()).regressions, regressed) << factor;
}

TEST(Compare, TinyAbsoluteChangesNeverCount) {
  const auto base = summary({row("a", "sfm", 0.00001, 0.2)});
  const auto cur = summary({row("a", "sfm", 0.00004, 0.9)});  // +300 % but below 0.1 mm and 1 s
  EXPECT_EQ(compareSummaries(base, cur, CompareOptions()).regressions, 0);
}

}  // namespace
}  // namespace bench

namespace bench {
namespace {
// A cell is left ungated only when every repeat is a reused recorded run (#43): one reused
// repeat beside new ones is judged as any cell.
TEST(Compare, OnlyAWhollyReusedCellIsNotGated) {
  nlohmann::json worse = row("ring", "colmap", 0.020, 10);
  worse["runs"] = 3;
  worse["reused"] = nlohmann::json::array({{{"repeat", 0}, {"from", "runs/ring/colmap/rep-0 of night-0"}}});
  const nlohmann::json base = summary({row("ring", "colmap", 0.010, 10)});
  EXPECT_EQ(compareSummaries(base, summary({worse}), CompareOptions()).regressions, 1) << "one reused repeat of three";
  worse["reused"].push_back({{"repeat", 1}, {"from", "x"}});
  worse["reused"].push_back({{"repeat", 2}, {"from", "y"}});
  const CompareResult all = compareSummaries(base, summary({worse}), CompareOptions());
  EXPECT_EQ(all.regressions, 0);
  EXPECT_NE(compareMarkdown(all, CompareOptions()).find("reused: every repeat is a recorded run"), std::string::npos);
}
}  // namespace
}  // namespace bench
