// Parameter sweeps: the expansion (grid, zip, names, errors with lines), and a sweep of six
// combinations run through bench run with its report section (the best setting per dataset).
#include <gtest/gtest.h>

#include <filesystem>

#include "src/config/config.h"
#include "src/config/sweep.h"
#include "tests/test_cli.h"
#include "tests/test_data.h"
#include "tests/test_paths.h"

namespace bench {
namespace {
namespace fs = std::filesystem;

TEST(Sweep, GridTimesZipWithDeterministicNames) {
  const auto c = sweepCombinations(nlohmann::json::parse(R"({"ratio": [0.7, 0.8], "max_keypoints": [2000, 4000, 8000]})"),
                                   nlohmann::json::parse(R"({"a": [1, 2], "mode": ["x", "y"]})"));
  ASSERT_EQ(c.size(), 12u);
  EXPECT_EQ(c[0], nlohmann::json::parse(R"({"a": 1, "mode": "x", "max_keypoints": 2000, "ratio": 0.7})"));
  EXPECT_EQ(c[11], nlohmann::json::parse(R"({"a": 2, "mode": "y", "max_keypoints": 8000, "ratio": 0.8})"));
  EXPECT_EQ(sweepName("sfm", c[0]), "sfm[a=1,max_keypoints=2000,mode=x,ratio=0.7]");
  const auto err = [](const char* grid, const char* zip) {
    try {
      sweepCombinations(nlohmann::json::parse(grid), nlohmann::json::parse(zip));
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(err(R"({"k": []})", "{}").find("sweep.k: must be a non-empty list"), std::string::npos);
  EXPECT_NE(err("{}", R"({"a": [1, 2], "b": [1]})").find("zip.b: has 1 values, the other zip lists 2"), std::string::npos);
  EXPECT_NE(err(R"({"a": [1]})", R"({"a": [1]})").find("sweep.a: is in zip too"), std::string::npos);
  EXPECT_NE(err(R"({"k": ["a/b"]})", "{}").find("they name run folders"), std::string::npos);
  EXPECT_NE(err(R"({"k": [[1]]})", "{}").find("values must be numbers"), std::string::npos);
}

TEST(Sweep, ConfigExpandsEachCombinationIntoAPipelineAndChecksIt) {
  const std::string d = scratchDir("sweep-config");
  const std::string head = "name: t\noutput: " + d + "/results\ndatasets:\n  - name: c\n    type: synthetic\npipelines:\n";
  const RunConfig c = parseConfig(head +
                                      "  - name: rgbd\n    type: rgbd\n    params: {max_depth: 8}\n"
                                      "    sweep: {loop_k: [0, 5, 10], ratio: [0.7, 0.8]}\n  - name: sfm\n    type: sfm\n",
                                  "c.yaml");
  ASSERT_EQ(c.pipelines.size(), 7u);
  EXPECT_EQ(c.pipelines[0].name, "rgbd[loop_k=0,ratio=0.7]");
  EXPECT_EQ(c.pipelines[5].name, "rgbd[loop_k=10,ratio=0.8]");
  EXPECT_EQ(c.pipelines[5].params, nlohmann::json::parse(R"({"max_depth": 8, "loop_k": 10, "ratio": 0.8})"));
  EXPECT_EQ(c.pipelines[5].sweep_base, "rgbd");
  EXPECT_EQ(PipelineSpec::fromJson(c.pipelines[5].toJson()).sweep, c.pipelines[5].sweep);
  EXPECT_FALSE(c.pipelines[6].toJson().contains("sweep"));  // unswept: as before
  // A value the pipeline refuses names the combination and the line of the swept option.
  const std::string bad = errorOf([&] { parseConfig(head + "  - name: rgbd\n    type: rgbd\n    sweep:\n      loop_k: [5, -3]\n", "c.yaml"); });
  EXPECT_NE(bad.find("c.yaml:10"), std::string::npos) << bad;
  EXPECT_NE(bad.find("rgbd[loop_k=-3]"), std::string::npos) << bad;
  const std::string twice =
      errorOf([&] { parseConfig(head + "  - name: rgbd\n    type: rgbd\n    params: {loop_k: 3}\n    sweep: {loop_k: [5, 6]}\n", "c.yaml"); });
  EXPECT_NE(twice.find("loop_k: is in params too"), std::string::npos) << twice;
}

TEST(Sweep, SixCombinationsRunAndTheReportNamesTheBestPerDataset) {
  const std::string d = scratchDir("sweep-run");
  const std::string data = generatedCorridorFolder("sweep-data", 16, 320, 240);
  const std::string cfg = writeText(
      d, "run.yaml",
      tinyConfig(d + "/results", data, "  - name: rgbd\n    type: rgbd\n    sweep: {max_keypoints: [300, 1500], ratio: [0.6, 0.7, 0.8]}\n"));
  const CliRun r = bench({"run", "--quiet", cfg}, d + "/run.log");
  ASSERT_EQ(r.code, 0) << r.output;
  const auto m = metrics(d + "/results/t/runs/tiny/rgbd[max_keypoints=1500,ratio=0.7]/rep-0");
  EXPECT_EQ(m["sweep"]["base"], "rgbd");
  EXPECT_EQ(m["sweep"]["params"]["ratio"], 0.7);
  const CliRun md = bench({"report", d + "/results/t", "--format", "md"}, d + "/report.log");
  ASSERT_EQ(md.code, 0) << md.output;
  EXPECT_NE(md.output.find("## Sweep: rgbd"), std::string::npos) << md.output;
  EXPECT_NE(md.output.find("| max_keypoints | ratio | tiny |"), std::string::npos) << md.output;
  const CliRun js = bench({"report", d + "/results/t", "--format", "json"}, d + "/report-json.log");
  ASSERT_EQ(js.code, 0);
  const std::string text = js.output.substr(js.output.find('{'));
  const auto j = nlohmann::json::parse(text);
  ASSERT_EQ(j["sweeps"].size(), 1u);
  const auto& s = j["sweeps"][0];
  ASSERT_EQ(s["combinations"].size(), 6u);
  // The best is the combination with the least mean ATE, and the markdown names the same one.
  std::string best;
  double least = 1e9;
  for (const auto& c : s["combinations"])
    if (c["cells"]["tiny"].is_object() && c["cells"]["tiny"]["mean"].get<double>() < least) {
      least = c["cells"]["tiny"]["mean"];
      best = c["pipeline"];
    }
  EXPECT_EQ(s["best"]["tiny"], best);
  EXPECT_NE(md.output.find("Best per dataset: tiny: " + best), std::string::npos) << md.output;
  // The sweep figures: ATE against each swept parameter, PDF and PNG.
  const CliRun f = bench({"report", d + "/results/t", "--figures", d + "/figures"}, d + "/figures.log");
  ASSERT_EQ(f.code, 0) << f.output;
  for (const char* name : {"sweep_rgbd_max_keypoints", "sweep_rgbd_ratio"})
    for (const char* ext : {".pdf", ".png"}) EXPECT_GT(fs::file_size(d + "/figures/" + name + ext), 5000u) << name << ext;
}

}  // namespace
}  // namespace bench
