// The reports as their readers meet them: the regression gate as CI calls it, the HTML page opened in Debian's headless Chromium
// (no script error, nothing fetched, tables sort on a real click, a run's detail opens with its
// plots, a screenshot kept under test-output/), the LaTeX tables compiled by pdflatex with
// booktabs, and the summary bench run prints on the terminal. One small matrix made once: a real
// pipeline (rgbd), an estimate with noise, one that is clearly broken (diverged) and one that
// crashes, two repeats each.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "src/results/metric_defs.h"
#include "src/util/subprocess.h"
#include "src/util/text.h"
#include "tests/test_cli.h"
#include "tests/test_data.h"
#include "tests/test_paths.h"

namespace bench {
namespace {
namespace fs = std::filesystem;

struct Matrix {
  std::string dir, results, output;
  int code = -1;
};

const Matrix& matrix() {
  static const Matrix m = [] {
    Matrix r;
    r.dir = scratchDir("html-report");
    const std::string data = generatedCorridorFolder("html-report-data", 24, 320, 240);
    const std::string gt = data + "/groundtruth.txt";
    const std::string pipes =
        "  - name: rgbd\n    type: rgbd\n"
        "  - name: noisy\n    type: external\n    params: {command: \"awk '/^#/ {next} {$2 += 0.003 * sin(NR); $3 += 0.002 * cos(NR); print}' " +
        gt +
        " > $BENCH_TRAJECTORY\"}\n"
        "  - name: flipped\n    type: external\n    params: {command: \"awk '/^#/ {next} {print $1, $2, $3, $4, 1, 0, 0, 0}' " +
        gt +
        " > $BENCH_TRAJECTORY\"}\n"
        "  - name: crash\n    type: external\n    params: {command: 'echo the tracker lost its map >&2; exit 3'}\n";
    const std::string cfg = writeText(r.dir, "config.yaml", tinyConfig(r.dir + "/results", data, pipes, "repeats: 2\n"));
    const CliRun run = bench({"run", cfg}, r.dir + "/run.log");
    r.code = run.code;
    r.output = run.output;
    r.results = r.dir + "/results/t";
    return r;
  }();
  return m;
}

TEST(TerminalSummary, BenchRunEndsWithTheTableAndThePaths) {
  const Matrix& m = matrix();
  ASSERT_EQ(m.code, 1) << m.output;  // a failed cell: exit 1, the rest of the matrix done
  const std::string& o = m.output;
  EXPECT_NE(o.find("dataset  pipeline  runs"), std::string::npos) << o;
  EXPECT_NE(o.find("tiny     rgbd       2/2"), std::string::npos) << o;
  EXPECT_NE(o.find("tiny     crash      0/2"), std::string::npos) << o;
  EXPECT_NE(o.find("FAILED"), std::string::npos);
  EXPECT_NE(o.find("2 DIVERGED"), std::string::npos) << o;
  EXPECT_NE(o.find("tiny / crash #0 failed:"), std::string::npos) << o;
  EXPECT_NE(o.find("tiny / flipped #1 diverged: the orientation error"), std::string::npos) << o;
  EXPECT_NE(o.find("report: " + m.results + "/index.html"), std::string::npos) << o;
  // --quiet: the last lines only.
  const CliRun q = bench({"run", "--quiet", "--resume", m.dir + "/config.yaml"}, m.dir + "/quiet.log");
  EXPECT_EQ(q.output.find("dataset  pipeline"), std::string::npos) << q.output;
  EXPECT_NE(q.output.find("tables: " + m.results + "/summary.md"), std::string::npos) << q.output;
}

TEST(HtmlReport, OpensInChromiumWithoutErrorsSortsAndShowsRuns) {
  const Matrix& m = matrix();
  const std::string page = m.results + "/index.html";
  ASSERT_TRUE(fs::exists(page)) << m.output;
  const std::string html = readFile(page);
  // Self-contained: no external script, stylesheet or image.
  EXPECT_EQ(html.find("<script src"), std::string::npos);
  EXPECT_EQ(html.find("<link"), std::string::npos);
  EXPECT_EQ(html.find("<img"), std::string::npos);
  ASSERT_TRUE(fs::exists("/usr/bin/chromium")) << "Debian's chromium is part of the test set-up: run scripts/install-deps.sh";
  const std::string out = (fs::current_path() / "test-output" / "html-report").string();
  fs::create_directories(out);
  fs::remove(out + "/check.json");
  const int rc = runCommand({"/usr/bin/python3", std::string(BENCH_SOURCE_DIR) + "/tests/browser/check_report.py", page, out}, out + "/check.json");
  std::string report = readFile(out + "/check.json");
  report = report.substr(report.find('\n') + 1);  // after the command line runCommand writes first
  ASSERT_EQ(rc, 0) << report;
  const nlohmann::json j = nlohmann::json::parse(report);
  EXPECT_TRUE(j["errors"].empty()) << report;
  EXPECT_EQ(j["checks"]["overview_rows"], 4) << report;
  EXPECT_EQ(j["checks"]["run_rows"], 8) << report;
  EXPECT_GE(j["checks"]["paper_tables"].get<int>(), 8) << report;
  // Every FAILED cell says why on hover: the crash's own message.
  EXPECT_GT(j["checks"]["failed_cells"].get<int>(), 0);
  EXPECT_EQ(j["checks"]["failed_cells"], j["checks"]["failed_cells_with_reason"]);
  EXPECT_NE(j["failed_reasons"][0].get<std::string>().find("exited with code 3 (stderr: the tracker lost its map)"), std::string::npos) << report;
  EXPECT_GT(j["checks"]["diverged_cells_with_reason"].get<int>(), 0) << report;
  // The trajectory overview (one ground truth and three estimates) and a run's three plots.
  EXPECT_EQ(j["checks"]["trajectory_plots"], 4) << report;
  EXPECT_EQ(j["checks"]["detail_plots"], 3) << report;  // top view, error over time, C2M histogram (rgbd has a cloud)
  EXPECT_GT(j["checks"]["detail_links"].get<int>(), 5) << report;
  const std::string png = readFile(out + "/report.png");
  ASSERT_GT(png.size(), 10000u);
  EXPECT_EQ(png.substr(1, 3), "PNG");
}

TEST(HtmlReport, BenchReportWritesThePageWithAbsoluteLinks) {
  const Matrix& m = matrix();
  const CliRun r = bench({"report", m.results, "--format", "html"}, m.dir + "/report.html");
  ASSERT_EQ(r.code, 0) << r.output.substr(0, 2000);
  EXPECT_NE(r.output.find("\"link_prefix\":\"" + fs::path(m.results).lexically_normal().string() + "/\""), std::string::npos);
  EXPECT_NE(r.output.find("<table class=\"sortable paper\" data-metric=\"ate_rmse\">"), std::string::npos);
  // A summary file alone has no runs to show: a clear error.
  const CliRun s = bench({"report", m.results + "/summary.json", "--format", "html"}, m.dir + "/report-summary.log");
  EXPECT_EQ(s.code, 2);
  EXPECT_NE(s.output.find("needs the results folder"), std::string::npos) << s.output;
}

TEST(LatexReport, CompilesWithPdflatexAndBooktabs) {
  const Matrix& m = matrix();
  ASSERT_TRUE(fs::exists("/usr/bin/pdflatex")) << "Debian's texlive-latex-base is part of the test set-up: run scripts/install-deps.sh";
  const std::string dir = m.dir + "/latex";
  fs::create_directories(dir);
  const CliRun r = bench({"report", m.results, "--format", "latex"}, dir + "/latex.log");
  ASSERT_EQ(r.code, 0) << r.output;
  writeText(dir, "tables.tex", r.output.substr(r.output.find('\n') + 1));  // after the command line
  EXPECT_NE(r.output.find("$^\\dagger$"), std::string::npos) << "diverged cells are marked";
  EXPECT_NE(r.output.find("\\textit{failed}"), std::string::npos);
  writeText(dir, "paper.tex", "\\documentclass{article}\n\\usepackage{booktabs}\n\\begin{document}\n\\input{tables.tex}\n\\end{document}\n");
  const int rc =
      runCommand({"/bin/sh", "-c", "cd '" + dir + "' && pdflatex -interaction=nonstopmode -halt-on-error paper.tex"}, dir + "/pdflatex.log");
  ASSERT_EQ(rc, 0) << tailOfFile(dir + "/pdflatex.log", 30);
  ASSERT_TRUE(fs::exists(dir + "/paper.pdf"));
  EXPECT_GT(fs::file_size(dir + "/paper.pdf"), 5000u);
  const std::string log = readFile(dir + "/paper.log");
  EXPECT_EQ(log.find("Undefined control sequence"), std::string::npos);
  EXPECT_EQ(log.find("Missing $ inserted"), std::string::npos);
}

// bench eval --run re-evaluates a run of this matrix with the options given (issue 21: the
// KITTI segment metric was ignored in this branch).
TEST(BenchEval, RunBranchHonoursItsOptions) {
  const Matrix& m = matrix();
  const std::string run = m.results + "/runs/tiny/noisy/rep-0";
  auto eval = [&](const std::vector<std::string>& extra, const std::string& name) {
    std::vector<std::string> args = {"eval", "--run", run};
    args.insert(args.end(), extra.begin(), extra.end());
    const CliRun r = bench(args, m.dir + "/" + name);
    EXPECT_EQ(r.code, 0) << r.output;
    return nlohmann::json::parse(r.output.substr(r.output.find('\n') + 1));
  };
  const nlohmann::json plain = eval({}, "eval-plain.log");
  EXPECT_FALSE(plain.contains("kitti_segments"));
  const nlohmann::json kitti = eval({"--kitti-segments"}, "eval-kitti.log");
  ASSERT_TRUE(kitti.contains("kitti_segments")) << kitti.dump(2);
  EXPECT_EQ(kitti["alignment"]["type"], "sim3");
  const nlohmann::json none = eval({"--align", "none"}, "eval-none.log");
  EXPECT_EQ(none["alignment"]["type"], "none");
  // The noise is 3 mm and 2 mm on x and y: unaligned, the ATE is that noise.
  EXPECT_NEAR(none["ape"]["translation_m"]["rmse"].get<double>(), std::sqrt(0.003 * 0.003 / 2 + 0.002 * 0.002 / 2), 4e-4) << none.dump(2);
}

// bench compare as CI calls it, on the summary.json bench run wrote: every gated figure made worse
// beyond its tolerance is a regression (exit 1), made better is not (exit 0), in its own direction
// (higher is better for the registered and model-tracked fractions); tolerances parse as
// percentages and anything else is an error; a figure renamed on either side fails loudly.
TEST(Gate, BenchCompareOnARealSummaryForEveryGatedMetricAndDirection) {
  const Matrix& m = matrix();
  nlohmann::json base = nlohmann::json::parse(readFile(m.results + "/summary.json"));
  nlohmann::json* rgbd = nullptr;
  for (auto& r : base["rows"])
    if (r["pipeline"] == "rgbd") rgbd = &r;
  ASSERT_NE(rgbd, nullptr);
  (*rgbd)["metrics"]["model_tracked"] = {{"mean", 0.9}, {"std", 0.0}, {"n", 2}, {"values", {0.9, 0.9}}};  // a tracker's figure
  // The gate ignores time changes under its absolute floor (CompareOptions::abs_time, 1 s: noise),
  // and this fixture's run may take less than that: its time is set well above the floor here, and
  // a doubling under the floor is checked to pass below.
  const double run_wall = (*rgbd)["metrics"]["wall_time"]["mean"].get<double>();
  (*rgbd)["metrics"]["wall_time"]["mean"] = 10.0;
  const std::string base_file = writeText(m.dir, "gate-base.json", base.dump());
  auto compare = [&](const nlohmann::json& cur, const std::vector<std::string>& extra, const std::string& name) {
    std::vector<std::string> args = {"compare", base_file, writeText(m.dir, name + ".json", cur.dump())};
    args.insert(args.end(), extra.begin(), extra.end());
    return bench(args, m.dir + "/" + name + ".log");
  };
  auto changed = [&](const std::string& key, double factor) {
    nlohmann::json cur = base;
    for (auto& r : cur["rows"])
      if (r["pipeline"] == "rgbd") r["metrics"][key]["mean"] = r["metrics"][key]["mean"].get<double>() * factor;
    return cur;
  };
  int gated = 0;
  for (const MetricDef& d : summaryMetrics()) {
    if (d.gate == Gate::None) continue;
    ASSERT_TRUE((*rgbd)["metrics"].contains(d.key)) << d.key << " is gated but the fixture does not measure it";
    ++gated;
    const double worse = d.higher_is_better ? 0.5 : 2.0, better = d.higher_is_better ? 1.05 : 0.5;
    const CliRun w = compare(changed(d.key, worse), {}, "gate-worse-" + d.key);
    EXPECT_EQ(w.code, 1) << d.key << "\n" << w.output;
    EXPECT_NE(w.output.find("| tiny | rgbd | " + d.key + " |"), std::string::npos) << w.output;
    EXPECT_NE(w.output.find("1 regression(s)"), std::string::npos) << d.key << "\n" << w.output;
    const CliRun b = compare(changed(d.key, better), {}, "gate-better-" + d.key);
    EXPECT_EQ(b.code, 0) << d.key << "\n" << b.output;
  }
  EXPECT_EQ(gated, 10);
  // Tolerances: 150 % lets a doubled ATE pass; a tolerance that is not a percentage is an error.
  EXPECT_EQ(compare(changed("ate_rmse", 2.0), {"--tol-accuracy", "150%"}, "gate-tol").code, 0);
  EXPECT_EQ(compare(changed("ate_rmse", 2.0), {"--tol-accuracy", "50"}, "gate-tol-bare").code, 1);
  EXPECT_EQ(compare(changed("wall_time", 2.0), {"--tol-time", "150%"}, "gate-tol-time").code, 0);
  // Under the absolute floor a doubled time is noise: 0.4 s -> 0.8 s passes.
  nlohmann::json quick = base, slower = base;
  for (auto* j : {&quick, &slower})
    for (auto& r : (*j)["rows"])
      if (r["pipeline"] == "rgbd") r["metrics"]["wall_time"]["mean"] = j == &quick ? 0.4 : 0.8;
  EXPECT_EQ(bench({"compare", writeText(m.dir, "gate-quick.json", quick.dump()), writeText(m.dir, "gate-slower.json", slower.dump())},
                  m.dir + "/gate-floor.log")
                .code,
            0);
  EXPECT_GT(run_wall, 0) << "the fixture's run measured its time";
  for (const char* bad : {"abc", "nan", "-5%", "inf"}) {
    const CliRun r = compare(base, {"--tol-accuracy", bad}, "gate-tol-bad");
    EXPECT_EQ(r.code, 2) << bad << "\n" << r.output;
    EXPECT_NE(r.output.find("takes a percentage"), std::string::npos) << r.output;
  }
  // A figure renamed in the new summary, or in the baseline: never skipped.
  nlohmann::json renamed = base;
  for (auto& r : renamed["rows"])
    if (r["pipeline"] == "rgbd") {
      r["metrics"]["ate"] = r["metrics"]["ate_rmse"];
      r["metrics"].erase("ate_rmse");
    }
  const CliRun n = compare(renamed, {}, "gate-renamed-new");
  EXPECT_EQ(n.code, 1) << n.output;
  EXPECT_NE(n.output.find("no longer measured"), std::string::npos) << n.output;
  EXPECT_NE(n.output.find("unknown metric 'ate' in the new summary"), std::string::npos) << n.output;
  const CliRun o = bench({"compare", writeText(m.dir, "gate-renamed-base.json", renamed.dump()), base_file}, m.dir + "/gate-renamed-base.log");
  EXPECT_EQ(o.code, 1) << o.output;
  EXPECT_NE(o.output.find("unknown metric 'ate' in the baseline"), std::string::npos) << o.output;
  // The unchanged summary passes.
  EXPECT_EQ(compare(base, {}, "gate-same").code, 0);
}

// A damaged manifest does not cost the tables or the page: the summary names the problem.
TEST(HtmlReport, ADamagedManifestStillGivesThePage) {
  const Matrix& m = matrix();
  const std::string copy = m.dir + "/damaged";
  fs::remove_all(copy);
  fs::copy(m.results, copy, fs::copy_options::recursive);
  for (const char* text : {"[1, 2]", "{not json"}) {
    writeText(copy, "manifest.json", text);
    fs::remove(copy + "/index.html");
    const CliRun r = bench({"summary", copy}, m.dir + "/damaged.log");
    EXPECT_EQ(r.code, 0) << text << "\n" << r.output;
    ASSERT_TRUE(fs::exists(copy + "/index.html")) << text;
    EXPECT_NE(readFile(copy + "/index.html").find("id=\"runs-table\""), std::string::npos);
  }
  EXPECT_NE(readFile(copy + "/summary.md").find("manifest.json: unreadable"), std::string::npos);
}

}  // namespace
}  // namespace bench
