// The regression gate: catches an accuracy regression, a time regression and a newly failing run;
// lets changes within tolerance pass.
#include <gtest/gtest.h>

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
  EXPECT_NE(compareMarkdown(failing, CompareOptions()).find("now failing: killed by signal 11"), std::string::npos);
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
}

TEST(Compare, TinyAbsoluteChangesNeverCount) {
  const auto base = summary({row("a", "sfm", 0.00001, 0.2)});
  const auto cur = summary({row("a", "sfm", 0.00004, 0.9)});  // +300 % but below 0.1 mm and 1 s
  EXPECT_EQ(compareSummaries(base, cur, CompareOptions()).regressions, 0);
}

}  // namespace
}  // namespace bench
