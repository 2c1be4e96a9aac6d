// A comparison counts what failed (#41): a pipeline that registers 3 of 16 views, or fails 1 of
// 3 repeats, is never the best of a table however small its error; every table says what each
// cell reconstructed; the gate flags a lost view or a newly failing repeat. End to end through
// `bench run`, `bench report` in every format and `bench compare`.
#include <gtest/gtest.h>

#include <fstream>

#include "src/report/summary.h"
#include "src/util/text.h"
#include "tests/test_cli.h"
#include "tests/test_data.h"
#include "tests/test_paths.h"

namespace bench {
namespace {

std::string write(const std::string& path, const std::string& text) {
  std::ofstream(path) << text;
  return path;
}

// The ground truth with 2 mm of deterministic zig-zag (all 16 views), its first `keep` poses
// exact (a pipeline that stopped early), or exact except on seed `fail_seed` (which fails).
std::string pipelines(const std::string& gt, int keep) {
  const std::string zig =
      "awk -v OFMT=%.9f -v CONVFMT=%.9f '/^#/ {print; next} {n++; $2 = $2 + (n % 2 ? 1 : -1) * 0.002; $3 = $3 + (n % 3 - 1) * 0.002; print}' " + gt;
  const std::string first = "awk '/^#/ {next} {n++; if (n <= " + std::to_string(keep) + ") print}' " + gt;
  return "  - name: full\n    type: external\n    params: {command: \"" + zig +
         " > $BENCH_TRAJECTORY\"}\n"
         "  - name: three\n    type: external\n    params: {command: \"" +
         first +
         " > $BENCH_TRAJECTORY\"}\n"
         "  - name: flaky\n    type: external\n    params: {command: \"if [ $BENCH_SEED = 2 ]; then echo lost >&2; exit 3; fi; cp " +
         gt + " $BENCH_TRAJECTORY\"}\n";
}

struct Matrix {
  std::string dir, results;
  CliRun run;
};

const Matrix& matrix() {
  static const Matrix m = [] {
    Matrix x;
    x.dir = scratchDir("fair-comparison");
    const std::string data = generatedCorridorFolder("fair-comparison-data", 16, 320, 240);
    const std::string cfg =
        write(x.dir + "/config.yaml", tinyConfig(x.dir + "/results", data, pipelines(data + "/groundtruth.txt", 3), "repeats: 3\nseed: 1\n"));
    x.run = bench({"run", cfg}, x.dir + "/run.log");
    x.results = x.dir + "/results/t";
    return x;
  }();
  return m;
}

TEST(FairComparison, ARunThatRegisteredThreeOfSixteenIsPartialAndSaysWhy) {
  const Matrix& m = matrix();
  EXPECT_EQ(m.run.code, 1) << m.run.output;  // the flaky repeat failed
  const nlohmann::json three = metrics(m.results + "/runs/tiny/three/rep-0");
  EXPECT_EQ(three["status"], "ok");
  ASSERT_TRUE(three.contains("partial")) << three.dump(1);
  EXPECT_NE(three["partial"].get<std::string>().find("fitted to 3 poses"), std::string::npos) << three["partial"];
  EXPECT_EQ(three["eval"]["registered"]["matched_frames"], 3);
  EXPECT_EQ(three["eval"]["registered"]["expected_frames"], 16);
  EXPECT_TRUE(three["eval"]["plausibility"]["partial"].get<bool>());
  EXPECT_LT(three["eval"]["ape"]["translation_m"]["rmse"].get<double>(), 1e-6);  // exact on what it kept: why it must not win
  EXPECT_EQ(three["eval"]["completeness"]["filled_frames"], 13);                 // the score that counts the lost views
  const nlohmann::json full = metrics(m.results + "/runs/tiny/full/rep-0");
  EXPECT_FALSE(full.contains("partial")) << full["partial"];
  EXPECT_GT(full["eval"]["ape"]["translation_m"]["rmse"].get<double>(), 1e-3);
  // The terminal: frames, the partial and failed repeats, each with its reason.
  EXPECT_NE(m.run.output.find("3/16"), std::string::npos) << m.run.output;
  EXPECT_NE(m.run.output.find("3 PARTIAL"), std::string::npos) << m.run.output;
  EXPECT_NE(m.run.output.find("1 FAILED"), std::string::npos) << m.run.output;
  EXPECT_NE(m.run.output.find("tiny / three #0 partial: the sim3 alignment (7 degrees of freedom) was fitted to 3 poses"), std::string::npos)
      << m.run.output;
}

TEST(FairComparison, NeitherThePartialNorTheFlakyCellIsTheBestOfAnyTable) {
  const Matrix& m = matrix();
  const nlohmann::json summary = nlohmann::json::parse(readFile(m.results + "/summary.json"));
  const nlohmann::json* flaky = summaryRow(summary, "tiny", "flaky");
  ASSERT_NE(flaky, nullptr);
  EXPECT_EQ((*flaky)["ok"], 2);
  EXPECT_EQ((*flaky)["metrics"]["ate_rmse"]["n"], 2);  // the statistics are over the successful repeats, stated
  EXPECT_EQ(completenessText(completenessOf(*flaky)), "16/16; 2 of 3 repeats");
  EXPECT_EQ(completenessText(completenessOf(*summaryRow(summary, "tiny", "three"))), "3/16");

  const CliRun md = bench({"report", m.results}, m.dir + "/report.md");
  ASSERT_EQ(md.code, 0) << md.output;
  // ATE: the exact-but-partial and the exact-but-flaky cells are marked; the only complete one is the best.
  const std::size_t at = md.output.find("## ATE rmse (m)");
  ASSERT_NE(at, std::string::npos) << md.output;
  const std::string ate = md.output.substr(at, md.output.find("\n## ", at + 1) - at);
  EXPECT_NE(ate.find("| tiny | **0.00"), std::string::npos) << ate;
  EXPECT_NE(
      ate.find("(16/16)** | 0.0000 ± 0.0000 [0.0000, 0.0000] (3/16) (PARTIAL) ‡ | 0.0000 ± 0.0000 [0.0000, 0.0000] (16/16; 2 of 3 repeats) ‡ |"),
      std::string::npos)
      << ate;
  EXPECT_NE(md.output.find("- tiny / three: partial (too little to align)"), std::string::npos) << md.output;
  EXPECT_NE(md.output.find("- tiny / flaky: 1 of 3 repeats failed"), std::string::npos) << md.output;
  // The relative tables and the Wilcoxon test leave both out, saying why.
  EXPECT_NE(md.output.find("## Relative to full: three"), std::string::npos);
  EXPECT_NE(md.output.find("‡ not comparable (left out of the mean and the Wilcoxon test):\n- tiny: three: partial"), std::string::npos) << md.output;
  EXPECT_NE(md.output.find("- tiny: flaky: 1 of 3 repeats failed"), std::string::npos) << md.output;
  EXPECT_EQ(md.output.find("Wilcoxon signed-rank"), std::string::npos) << "no comparable pair: no test";
  // The headline that counts lost frames is a table of its own by default, and the partial cell is far off there.
  EXPECT_NE(md.output.find("## ATE rmse, lost frames filled (ETH3D) (m)"), std::string::npos) << md.output;

  const CliRun json = bench({"report", m.results, "--format", "json"}, m.dir + "/report.json");
  ASSERT_EQ(json.code, 0) << json.output;
  const nlohmann::json j = nlohmann::json::parse(json.output.substr(json.output.find('\n') + 1));  // after the "$ bench ..." line
  bool saw_ate = false;
  for (const auto& t : j["tables"]) {
    for (const auto& row : t["rows"]) {
      for (const char* p : {"three", "flaky"}) {
        if (!row["cells"].contains(p) || !row["cells"][p].is_object()) continue;
        EXPECT_FALSE(row["cells"][p]["best"].get<bool>()) << t["metric"] << " " << p;
        EXPECT_FALSE(row["cells"][p]["ranked"].get<bool>()) << t["metric"] << " " << p;
        EXPECT_FALSE(row["cells"][p]["not_ranked"].get<std::string>().empty());
      }
    }
    if (t["metric"] == "ate_rmse") {
      saw_ate = true;
      const auto& cells = t["rows"][0]["cells"];
      EXPECT_TRUE(cells["full"]["best"].get<bool>());
      EXPECT_EQ(cells["three"]["completeness"], "3/16");
      EXPECT_EQ(cells["three"]["frames"]["expected"], 16);
      EXPECT_EQ(cells["flaky"]["ok"], 2);
      EXPECT_EQ(cells["flaky"]["runs"], 3);
    }
  }
  EXPECT_TRUE(saw_ate);

  const CliRun csv = bench({"report", m.results, "--format", "csv"}, m.dir + "/report.csv");
  ASSERT_EQ(csv.code, 0);
  EXPECT_NE(csv.output.find(",ok,3,3,3,1,16,16,yes,"), std::string::npos) << csv.output;  // full: n, ok, runs, share, frames, ranked
  EXPECT_NE(csv.output.find(",partial,3,3,3,0.1875,3,16,no,partial (too little to align)"), std::string::npos) << csv.output;
  EXPECT_NE(csv.output.find(",ok,2,2,3,1,16,16,no,1 of 3 repeats failed"), std::string::npos) << csv.output;

  const CliRun tex = bench({"report", m.results, "--format", "latex"}, m.dir + "/report.tex");
  ASSERT_EQ(tex.code, 0);
  EXPECT_NE(tex.output.find("{\\scriptsize (3/16)}$^\\S$$^\\ddagger$"), std::string::npos) << tex.output;
  EXPECT_NE(tex.output.find("{\\scriptsize (16/16; 2 of 3 repeats)}$^\\ddagger$"), std::string::npos) << tex.output;

  const std::string html = readFile(m.results + "/index.html");
  EXPECT_NE(html.find("<small class=\"frames\">(3/16)</small> <span class=\"tag\">PARTIAL</span>"), std::string::npos);
  EXPECT_NE(html.find("title=\"not ranked: 1 of 3 repeats failed"), std::string::npos);
  const std::string tables = readFile(m.results + "/tables.md");
  EXPECT_NE(tables.find("(3/16) (PARTIAL)"), std::string::npos) << tables;
  EXPECT_NE(tables.find("(16/16; 2 of 3 repeats)"), std::string::npos) << tables;
}

TEST(FairComparison, TheGateFlagsALostViewAndANewlyFailingRepeat) {
  const Matrix& m = matrix();
  // Against itself: nothing moved.
  const std::string s = m.results + "/summary.json";
  EXPECT_EQ(bench({"compare", s, s}, m.dir + "/self.log").code, 0);
  // The baseline as it was when `three` registered every view and `flaky` every repeat.
  nlohmann::json base = nlohmann::json::parse(readFile(s));
  for (auto& r : base["rows"]) {
    if (r["pipeline"] == "full") continue;
    r["ok"] = r["runs"];
    r["failures"] = nlohmann::json::array();
    r["partial"] = nlohmann::json::array();
    r["metrics"]["registered"]["mean"] = 1.0;
    r["frames"] = {{"expected", 16}, {"registered", {16, 16, 16}}};
  }
  const CliRun g = bench({"compare", write(m.dir + "/base.json", base.dump()), s}, m.dir + "/gate.log");
  EXPECT_EQ(g.code, 1) << g.output;
  EXPECT_NE(g.output.find("| tiny | flaky | | | | | **REGRESSION**: now failing: 2 of 3 repeats succeed (baseline: 3 of 3)"), std::string::npos)
      << g.output;
  EXPECT_NE(g.output.find(
                "| tiny | three | registered | 1 | 0.1875 | -81.2 % | **REGRESSION**: registered share fell 1.000 -> 0.188 (16/16 -> 3/16 frames)"),
            std::string::npos)
      << g.output;
  EXPECT_NE(g.output.find("now partial: 3 of 3 repeats (baseline: 0)"), std::string::npos) << g.output;
}

}  // namespace
}  // namespace bench
