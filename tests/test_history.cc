// A nightly with a memory (#43): the noise of a cell from its sessions in the results database,
// and the gate that reads it. A deterministic +15 % step is caught on a cell whose nights agree;
// the same move on a cell whose nights scatter by about as much is within its noise and passes
// (the floor tolerance alone would have failed it); a bimodal cell (two results that alternate)
// and a cell that fails now and then are reported UNSTABLE, neither failing nor passing; with
// fewer than three sessions the floor decides alone. The history view marks the step at the
// session where the pipeline's params changed and says what changed.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "src/core/noise_model.h"
#include "src/db/results_db.h"
#include "src/history/history_model.h"
#include "src/history/history_views.h"
#include "src/history/noise_gate.h"
#include "src/report/compare.h"
#include "src/report/summary.h"
#include "src/util/subprocess.h"
#include "tests/results_fixture.h"
#include "tests/test_cli.h"
#include "tests/test_data.h"
#include "tests/test_paths.h"

namespace bench {
namespace {
namespace fs = std::filesystem;

using testing_results::Cell;
using testing_results::makeFolder;

// Night k's relative scatter: small (about 1 %) or large (about 8 %, up to 12 %), fixed numbers so
// the test is the same on every machine.
constexpr double kSmall[] = {0.004, -0.011, 0.008, -0.006, 0.012, -0.002, 0.005, -0.009};
constexpr double kLarge[] = {0.09, -0.12, 0.05, -0.08, 0.11, -0.04, 0.10, -0.07};

std::string night(int k) {
  char b[32];
  std::snprintf(b, sizeof b, "2026-12-%02dT02:00:00Z", k + 1);
  return b;
}

std::vector<double> three(double v) { return {v * 0.998, v, v * 1.002}; }

const CompareRow* rowOf(const CompareResult& r, const std::string& pipeline, const std::string& metric) {
  for (const CompareRow& row : r.rows)
    if (row.pipeline == pipeline && row.metric == metric) return &row;
  return nullptr;
}

TEST(NoiseModel, SpreadIsRobustAndTwoGroupsAreNamed) {
  // Ordinary noise: the median and 1.4826 MAD; one wild night does not inflate it.
  const NoiseModel n = fitNoise({10.0, 10.2, 9.8, 10.1, 9.9, 10.3, 14.0});
  EXPECT_FALSE(n.bimodal);
  EXPECT_FALSE(n.step);
  EXPECT_DOUBLE_EQ(n.centre, 10.1);
  EXPECT_NEAR(n.sigma, 1.4826 * 0.2, 1e-12);
  EXPECT_NEAR(noiseZ(0.2 * 1.4826 * 3.5, n), 3.5, 1e-9);
  // Two results that alternate: bimodal, whatever the order of the first two.
  const NoiseModel b = fitNoise({10.0, 20.1, 10.2, 19.9, 10.1, 20.0});
  EXPECT_TRUE(b.bimodal);
  EXPECT_DOUBLE_EQ(b.low, 10.1);
  EXPECT_DOUBLE_EQ(b.high, 20.0);
  EXPECT_EQ(b.low_n, 3);
  // One switch is a step: its spread is measured within the groups, its centre is the later one.
  const NoiseModel s = fitNoise({10.0, 10.1, 9.9, 10.0, 15.0, 15.1, 14.9});
  EXPECT_FALSE(s.bimodal);
  EXPECT_TRUE(s.step);
  EXPECT_EQ(s.step_at, 4);
  EXPECT_DOUBLE_EQ(s.centre, 15.0);
  EXPECT_LT(s.sigma, 0.2);
  // A deterministic cell: any change is beyond its noise, no change is not.
  const NoiseModel d = fitNoise({5.0, 5.0, 5.0});
  EXPECT_EQ(d.sigma, 0);
  EXPECT_TRUE(std::isinf(noiseZ(0.01, d)));
  EXPECT_EQ(noiseZ(0, d), 0);
  // Repeats of one session apart by more than 2x (and the floor) are not one result.
  EXPECT_TRUE(repeatsDisagree({0.010, 0.025, 0.011}, 1e-4));
  EXPECT_FALSE(repeatsDisagree({0.010, 0.012, 0.011}, 1e-4));
  EXPECT_FALSE(repeatsDisagree({0.00001, 0.00005}, 1e-4)) << "below the floor nothing disagrees";
}

// Six nights of four cells, then a new night; the gate against the first night's summary.
struct Nights {
  std::string root, latest;
  nlohmann::json baseline, current;
  std::unique_ptr<ResultsDb> db;
};

Nights nights(const std::string& name, int sessions, double steady_new, double noisy_new) {
  Nights n;
  n.root = scratchDir(name);
  n.db = ResultsDb::openForWriting(defaultDatabasePath(n.root));
  std::string first;
  for (int k = 0; k < sessions; ++k) {
    std::vector<double> flaky = three(0.020);
    if (k % 2 == 1) flaky[2] = NAN;  // a repeat fails every other night
    const std::string f = makeFolder(n.root, "night-" + std::to_string(k), night(k), "rev" + std::to_string(k),
                                     {{"ring", "steady", three(0.010 * (1 + kSmall[k]))},
                                      {"ring", "noisy", three(0.010 * (1 + kLarge[k]))},
                                      {"ring", "bimodal", three(k % 2 ? 0.020 : 0.010)},
                                      {"ring", "flaky", flaky}});
    n.db->importFolder(f);
    if (k == 0) first = f;
  }
  n.baseline = collectSummary(first);
  n.latest = makeFolder(n.root, "night-new", night(sessions), "rev-new",
                        {{"ring", "steady", three(steady_new)},
                         {"ring", "noisy", three(noisy_new)},
                         {"ring", "bimodal", three(0.020)},
                         {"ring", "flaky", {0.020, NAN, NAN}}});
  n.db->importFolder(n.latest);
  n.current = collectSummary(n.latest);
  return n;
}

TEST(NoiseGate, AStepIsCaughtNoiseAndUnstableCellsAreNot) {
  const double base = 0.010 * (1 + kSmall[0]);
  // steady: +15 % on a cell whose nights agree within ~1 %; noisy: +12 % on a cell whose nights
  // scatter by ~8 %.
  const Nights n = nights("history-gate", 6, base * 1.15, 0.010 * (1 + kLarge[0]) * 1.12);
  const NoiseTable table = noiseFromDatabase(*n.db, n.latest, n.current, HistoryOptions());

  // Without the noise, the floor tolerance (10 %) fails all four cells.
  const CompareResult plain = compareSummaries(n.baseline, n.current, CompareOptions());
  EXPECT_EQ(plain.regressions, 3 + 1) << compareMarkdown(plain, CompareOptions());  // steady, noisy, bimodal ATE; flaky's lost repeats

  CompareOptions o;
  o.noise = &table;
  const CompareResult r = compareSummaries(n.baseline, n.current, o);
  const std::string md = compareMarkdown(r, o);
  const CompareRow* steady = rowOf(r, "steady", "ate_rmse");
  ASSERT_NE(steady, nullptr) << md;
  EXPECT_TRUE(steady->regressed) << md;
  EXPECT_NE(steady->note.find("beyond the noise of its last 6 sessions"), std::string::npos) << steady->note;
  const CompareRow* noisy = rowOf(r, "noisy", "ate_rmse");
  ASSERT_NE(noisy, nullptr);
  EXPECT_FALSE(noisy->regressed) << md;
  EXPECT_NE(noisy->note.find("within the noise of its last 6 sessions"), std::string::npos) << noisy->note;
  const CompareRow* bimodal = rowOf(r, "bimodal", "ate_rmse");
  ASSERT_NE(bimodal, nullptr);
  EXPECT_FALSE(bimodal->regressed);
  EXPECT_TRUE(bimodal->unstable) << md;
  const CompareRow* flaky = rowOf(r, "flaky", "-");
  ASSERT_NE(flaky, nullptr) << md;
  EXPECT_FALSE(flaky->regressed);
  EXPECT_TRUE(flaky->unstable);
  EXPECT_NE(flaky->note.find("a repeat failed in 3 of its last 6 sessions"), std::string::npos) << flaky->note;
  EXPECT_EQ(r.regressions, 1) << md;
  EXPECT_GE(r.unstable, 2);
  EXPECT_NE(md.find("**UNSTABLE** (not gated)"), std::string::npos);
  EXPECT_NE(md.find("| ring | steady | ate_rmse |"), std::string::npos);

  // An ordinary night of the noisy cell (-4 %, inside its scatter) passes, and so does steady's.
  const Nights quiet = nights("history-quiet", 6, base * 1.004, 0.010 * 0.96);
  const NoiseTable qt = noiseFromDatabase(*quiet.db, quiet.latest, quiet.current, HistoryOptions());
  CompareOptions qo;
  qo.noise = &qt;
  const CompareResult q = compareSummaries(quiet.baseline, quiet.current, qo);
  EXPECT_EQ(q.regressions, 0) << compareMarkdown(q, qo);
}

TEST(NoiseGate, FewerThanThreeSessionsLeaveTheFloorToDecide) {
  const double base = 0.010 * (1 + kSmall[0]);
  const Nights n = nights("history-short", 2, base * 1.15, 0.010 * (1 + kLarge[0]) * 1.12);
  const NoiseTable table = noiseFromDatabase(*n.db, n.latest, n.current, HistoryOptions());
  CompareOptions o;
  o.noise = &table;
  const CompareResult r = compareSummaries(n.baseline, n.current, o);
  EXPECT_TRUE(rowOf(r, "steady", "ate_rmse")->regressed);
  EXPECT_TRUE(rowOf(r, "noisy", "ate_rmse")->regressed) << "two nights are no noise model";
  // A folder the database never saw is an error naming the command that records it.
  EXPECT_TRUE(throwsWith([&] { noiseFromDatabase(*n.db, n.root + "/elsewhere", n.current, HistoryOptions()); }, "bench db import"))
      << "an unrecorded folder was accepted";
}

TEST(History, TheStepIsMarkedWhereTheParamsChangedAndSaysWhat) {
  const std::string root = scratchDir("history-view");
  const auto db = ResultsDb::openForWriting(defaultDatabasePath(root));
  for (int k = 0; k < 7; ++k) {
    const bool changed = k >= 4;  // ratio 0.8 -> 0.75 on night 4: ATE +30 %
    db->importFolder(makeFolder(root, "night-" + std::to_string(k), night(k), "rev" + std::to_string(k),
                                {{"ring", "sfm", three(0.010 * (1 + kSmall[k]) * (changed ? 1.3 : 1.0))}, {"ring", "colmap", three(0.02)}},
                                {{"ratio", changed ? 0.75 : 0.8}}));
  }
  HistoryOptions o;
  o.dataset = "ring";
  o.pipeline = "sfm";
  const std::vector<CellHistory> cells = cellHistories(*db, o);
  ASSERT_EQ(cells.size(), 1u);
  const CellHistory& h = cells[0];
  ASSERT_EQ(h.points.size(), 7u);
  for (int k = 0; k < 7; ++k) EXPECT_EQ(h.points[static_cast<std::size_t>(k)].step, k == 4) << "night " << k;
  EXPECT_NEAR(h.points[4].change, 0.3, 0.03);
  bool said = false;
  for (const std::string& c : h.points[4].changes) said |= c == "pipeline params: ratio 0.8 -> 0.75";
  EXPECT_TRUE(said) << "night 4's changes do not name the param";
  EXPECT_EQ(h.points[5].changes, std::vector<std::string>{"revision rev4 -> rev5"});
  EXPECT_FALSE(h.unstable) << h.unstable_why << ": a step is not bimodal";
  EXPECT_EQ(h.points[0].ok, 3);
  EXPECT_NEAR(*h.points[0].mean, 0.010 * (1 + kSmall[0]), 1e-12);

  const std::string text = historyText(cells);
  EXPECT_NE(text.find("ring/sfm - ATE rmse (m), 7 sessions"), std::string::npos) << text;
  EXPECT_NE(text.find("STEP +3"), std::string::npos) << text;
  EXPECT_NE(text.find("pipeline params: ratio 0.8 -> 0.75"), std::string::npos) << text;
  const std::string html = historyHtml(cells, "History", defaultDatabasePath(root));
  EXPECT_NE(html.find("<svg"), std::string::npos);
  EXPECT_NE(html.find("1 step beyond the noise"), std::string::npos);
  EXPECT_NE(html.find("ratio 0.8 -&gt; 0.75"), std::string::npos);
  EXPECT_EQ(html.find("src=\"http"), std::string::npos) << "the page fetches nothing";
  EXPECT_EQ(html.find("href=\"http"), std::string::npos) << "the page fetches nothing";

  // Every cell when none is chosen; an unknown metric names the ones there are.
  EXPECT_EQ(cellHistories(*db, HistoryOptions()).size(), 2u);
  HistoryOptions bad;
  bad.metric = "ate_rsme";
  EXPECT_TRUE(throwsWith([&] { cellHistories(*db, bad); }, "ate_rmse")) << "an unknown metric was accepted";
}

// The "done when" of #43: a generated 12-commit history opens in headless Chromium with the step
// drawn and marked, and at the step what changed in the cell's identity; a bimodal cell says so,
// a failed session says why on hover.
TEST(History, ATwelveCommitHistoryOpensInChromiumWithItsStep) {
  const std::string root = scratchDir("history-page");
  const auto db = ResultsDb::openForWriting(defaultDatabasePath(root));
  for (int k = 0; k < 12; ++k) {
    const bool changed = k >= 8;  // ratio 0.8 -> 0.75 at commit 8: ATE +30 %
    const double x = 0.010 * (1 + kSmall[k % 8]) * (changed ? 1.3 : 1.0);
    std::vector<double> tracker = three(0.03 * (1 + kSmall[(k + 3) % 8]));
    if (k == 5) tracker = {NAN, NAN, NAN};
    db->importFolder(makeFolder(root, "night-" + std::to_string(k), night(k), "commit" + std::to_string(k),
                                {{"ring", "sfm", three(x)}, {"ring", "colmap", three(k % 2 ? 0.020 : 0.010)}, {"ring", "tracker", tracker}},
                                {{"ratio", changed ? 0.75 : 0.8}}));
  }
  const std::vector<CellHistory> cells = cellHistories(*db, HistoryOptions());
  ASSERT_EQ(cells.size(), 3u);
  for (const CellHistory& h : cells) {
    int steps = 0;
    for (const HistoryPoint& p : h.points) steps += p.step;
    EXPECT_EQ(steps, h.pipeline == "sfm" ? 1 : 0) << h.pipeline << ": " << historyText({h});
  }
  const std::string page = root + "/history.html";
  writeText(root, "history.html", historyHtml(cells, "History: every cell", defaultDatabasePath(root)));
  ASSERT_TRUE(fs::exists("/usr/bin/chromium")) << "Debian's chromium is part of the test set-up: run scripts/install-deps.sh";
  const std::string out = (fs::current_path() / "test-output" / "history-page").string();
  fs::create_directories(out);
  fs::remove(out + "/check.json");  // runCommand appends
  const int rc = runCommand({"/usr/bin/python3", std::string(BENCH_SOURCE_DIR) + "/tests/browser/check_history.py", page, out}, out + "/check.json");
  std::string report = readFile(out + "/check.json");
  report = report.substr(report.find('\n') + 1);  // after the command line runCommand writes first
  ASSERT_EQ(rc, 0) << report;
  const nlohmann::json j = nlohmann::json::parse(report);
  EXPECT_EQ(j["checks"]["cells"], 3) << report;
  EXPECT_EQ(j["checks"]["step_marks"], 1) << report;
  EXPECT_EQ(j["checks"]["step_rows"], 1) << report;
  ASSERT_EQ(j["checks"]["step_changes"].size(), 1u) << report;
  EXPECT_NE(j["checks"]["step_changes"][0].get<std::string>().find("pipeline params: ratio 0.8 -> 0.75"), std::string::npos) << report;
  EXPECT_NE(j["checks"]["step_mark_titles"][0].get<std::string>().find("ratio 0.8 -> 0.75"), std::string::npos) << report;
  ASSERT_EQ(j["checks"]["unstable"].size(), 1u) << report;
  EXPECT_NE(j["checks"]["unstable"][0].get<std::string>().find("bimodal over its last 10 sessions"), std::string::npos) << report;
  EXPECT_EQ(j["checks"]["failed_cells"], 1) << report;
  EXPECT_EQ(j["checks"]["failed_cells_with_reason"], 1) << report;
  const std::string png = readFile(out + "/history.png");
  ASSERT_GT(png.size(), 10000u);
  EXPECT_EQ(png.substr(1, 3), "PNG");
}

// The nightly with a memory end to end: each `bench run` records its runs in OUTPUT/bench.db;
// `bench history` shows the cell over its nights; `bench compare --db` fails a +15 % night of a
// cell whose nights agree and passes an ordinary one. The pipeline's error comes from the
// environment, so every night has the same identity (only the data of the night differs).
TEST(HistoryCommand, RunsAreRecordedAndTheGateReadsThem) {
  const std::string d = scratchDir("history-cli");
  const std::string data = generatedCorridorFolder("history-cli-data", 12, 160, 120);
  const std::string pipeline =
      "  - name: p\n    type: external\n    params: {command: \"awk '/^#/ {next} {$2 += (NR % 2 ? 1 : -1) * ENVIRON[\\\"OFFSET\\\"]; print}' " +
      data + "/groundtruth.txt > $BENCH_TRAJECTORY\"}\n";
  auto night = [&](int k, double offset) {
    std::string cfg = tinyConfig(d + "/results", data, pipeline);
    cfg.replace(cfg.find("name: t\n"), 8, "name: night-" + std::to_string(k) + "\n");
    const std::string file = writeText(d, "night-" + std::to_string(k) + ".yaml", cfg);
    const CliRun r = bench({"run", "--quiet", file}, d + "/run.log", {"OFFSET=" + std::to_string(offset)});
    EXPECT_EQ(r.code, 0) << r.output;
    EXPECT_NE(r.output.find("database: " + d + "/results/bench.db (1 runs recorded)"), std::string::npos) << r.output;
  };
  const double offsets[] = {0.0200, 0.0202, 0.0198, 0.0201};
  for (int k = 0; k < 4; ++k) night(k, offsets[k]);
  night(4, 0.0200 * 1.15);
  night(5, 0.0200 * 1.003);
  const std::string db = d + "/results/bench.db";

  const CliRun h = bench({"history", "--db", db, "--cell", "tiny/p"}, d + "/history.log");
  ASSERT_EQ(h.code, 0) << h.output;
  EXPECT_NE(h.output.find("tiny/p - ATE rmse (m), 6 sessions"), std::string::npos) << h.output;
  EXPECT_NE(h.output.find("STEP +1"), std::string::npos) << h.output;
  const CliRun page = bench({"history", "--db", db, "--html", d + "/history.html"}, d + "/page.log");
  ASSERT_EQ(page.code, 0) << page.output;
  EXPECT_NE(readFile(d + "/history.html").find("<svg"), std::string::npos);
  EXPECT_NE(bench({"history", "--db", db, "--cell", "tiny/q"}, d + "/none.log").output.find("no runs of tiny/q"), std::string::npos);

  const CliRun step = bench({"compare", d + "/results/night-0", d + "/results/night-4", "--db", db, "--tol-time", "10000%"}, d + "/step.log");
  EXPECT_EQ(step.code, 1) << step.output;
  EXPECT_NE(step.output.find("beyond the noise of its last 4 sessions"), std::string::npos) << step.output;
  // The wall time of a 0.3 s run is the machine's load, not the cell's (a loaded test machine once
  // made night 5 take 1.5 s): only the accuracy is judged here.
  const CliRun quiet = bench({"compare", d + "/results/night-0", d + "/results/night-5", "--db", db, "--tol-time", "10000%"}, d + "/quiet.log");
  EXPECT_EQ(quiet.code, 0) << quiet.output;
  EXPECT_NE(quiet.output.find("| tiny | p | ate_rmse |"), std::string::npos) << quiet.output;
  // A database that is not one is an error, and the run is still recorded in its folder.
  writeText(d, "not.db", "not a database");
  const CliRun bad =
      bench({"compare", d + "/results/night-0", d + "/results/night-5", "--db", d + "/not.db", "--tol-time", "10000%"}, d + "/bad.log");
  EXPECT_EQ(bad.code, 2) << bad.output;
}

// Reuse by identity (#43 item 4): a reference pipeline with `reuse: true` whose identity and
// tools are unchanged is put back from the database, not run again (its program's output here
// would differ: OFFSET changed), says where it came from, is recorded once, survives --resume,
// and the gate does not judge it; a change of its params makes it run.
TEST(HistoryCommand, AReferencePipelineIsReusedByIdentity) {
  const std::string d = scratchDir("history-reuse");
  const std::string data = generatedCorridorFolder("history-reuse-data", 12, 160, 120);
  auto pipeline = [&](const std::string& name, const std::string& extra) {
    return "  - name: " + name + "\n    type: external\n" + extra +
           "    params: {command: \"awk '/^#/ {next} {$2 += (NR % 2 ? 1 : -1) * ENVIRON[\\\"OFFSET\\\"]; print}' " + data +
           "/groundtruth.txt > $BENCH_TRAJECTORY\"}\n";
  };
  auto night = [&](const std::string& name, double offset, const std::string& ref_extra, const std::vector<std::string>& flags = {}) {
    std::string cfg = tinyConfig(d + "/results", data, pipeline("ref", "    reuse: true\n" + ref_extra) + pipeline("p", ""));
    cfg.replace(cfg.find("name: t\n"), 8, "name: " + name + "\n");
    const std::string file = writeText(d, name + ".yaml", cfg);
    std::vector<std::string> args = {"run", file};
    args.insert(args.end(), flags.begin(), flags.end());
    return bench(args, d + "/" + name + ".log", {"OFFSET=" + std::to_string(offset)});
  };
  const CliRun first = night("night-0", 0.02, "");
  ASSERT_EQ(first.code, 0) << first.output;
  EXPECT_NE(first.output.find("(2 runs recorded)"), std::string::npos) << first.output;
  const CliRun second = night("night-1", 0.03, "");
  ASSERT_EQ(second.code, 0) << second.output;
  EXPECT_NE(second.output.find("tiny / ref #0: reused runs/tiny/ref/rep-0 of " + d + "/results/night-0"), std::string::npos) << second.output;
  EXPECT_NE(second.output.find("2 runs, 1 ran, 0 skipped, 0 failed, 1 reused"), std::string::npos) << second.output;
  EXPECT_NE(second.output.find("(1 runs recorded, 1 reused (recorded before))"), std::string::npos) << second.output;
  const std::string r0 = d + "/results/night-0/runs/tiny/ref/rep-0", r1 = d + "/results/night-1/runs/tiny/ref/rep-0";
  const nlohmann::json m0 = metrics(r0), m1 = metrics(r1);
  EXPECT_EQ(m1["eval"]["ape"]["translation_m"]["rmse"], m0["eval"]["ape"]["translation_m"]["rmse"]) << "the recorded figures, not a new run's";
  EXPECT_EQ(m1["reused"]["results_folder"], d + "/results/night-0");
  EXPECT_EQ(readFile(r1 + "/trajectory.txt"), readFile(r0 + "/trajectory.txt")) << "the original folder's files come with it";
  EXPECT_GT(metrics(d + "/results/night-1/runs/tiny/p/rep-0")["eval"]["ape"]["translation_m"]["rmse"].get<double>(),
            1.3 * m0["eval"]["ape"]["translation_m"]["rmse"].get<double>())
      << "the pipeline without reuse ran with the new offset";
  EXPECT_NE(readFile(d + "/results/night-1/summary.md").find("## Reused runs"), std::string::npos);
  // The gate does not judge a cell whose every repeat is reused; the other cell is judged.
  const CliRun gate = bench({"compare", d + "/results/night-0", d + "/results/night-1"}, d + "/gate.log");
  EXPECT_EQ(gate.code, 1) << gate.output;
  EXPECT_NE(gate.output.find("| tiny | ref | | | | | reused: every repeat is a recorded run of the same identity and tools (not gated) |"),
            std::string::npos)
      << gate.output;
  EXPECT_NE(gate.output.find("| tiny | p | ate_rmse |"), std::string::npos) << gate.output;
  // --resume keeps the reused run (its identity is the planned one's).
  const CliRun resumed = night("night-1", 0.03, "", {"--resume"});
  EXPECT_NE(resumed.output.find("2 runs, 0 ran, 2 skipped"), std::string::npos) << resumed.output;
  // Other params: another identity, so it runs.
  const CliRun changed = night("night-2", 0.03, "    timeout: 300\n");
  ASSERT_EQ(changed.code, 0) << changed.output;
  EXPECT_EQ(changed.output.find(": reused "), std::string::npos) << changed.output;
  EXPECT_NE(changed.output.find("2 runs, 2 ran"), std::string::npos) << changed.output;
}

}  // namespace
}  // namespace bench
