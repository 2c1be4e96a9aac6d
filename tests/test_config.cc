// Config parsing: every error names the key and the line.
#include <gtest/gtest.h>

#include "src/config/config.h"
#include "src/util/error.h"

namespace bench {
namespace {

std::string errorOf(const std::string& yaml) {
  try {
    parseConfig(yaml, "c.yaml");
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

const char* kGood = R"(name: t
output: /tmp/bench-config-test
repeats: 2
datasets:
  - name: corridor
    type: synthetic
    synthetic: {frames: 10, width: 64, height: 48}
pipelines:
  - name: colmap
    type: colmap
    params: {matching: sequential, overlap: 5}
evaluation:
  alignment: se3
  rpe: {delta: 1, unit: m, all_pairs: true}
)";

TEST(Config, ParsesAGoodConfig) {
  const RunConfig c = parseConfig(kGood, "c.yaml");
  EXPECT_EQ(c.name, "t");
  EXPECT_EQ(c.repeats, 2);
  ASSERT_EQ(c.datasets.size(), 1u);
  EXPECT_EQ(c.datasets[0].synthetic.frames, 10);
  EXPECT_EQ(c.datasets[0].path, "/tmp/bench-config-test/_data/corridor");
  EXPECT_EQ(c.pipelines[0].params["overlap"], 5);
  EXPECT_EQ(c.eval.alignment, Alignment::Se3);
  EXPECT_EQ(c.eval.rpe.unit, DeltaUnit::Meters);
  EXPECT_TRUE(c.eval.rpe.all_pairs);
}

TEST(Config, UnknownKeysNameKeyAndLine) {
  std::string y = kGood;
  y.replace(y.find("repeats"), 7, "repeets");
  EXPECT_NE(errorOf(y).find("c.yaml:3: repeets: unknown key"), std::string::npos) << errorOf(y);
  y = kGood;
  y.replace(y.find("type: synthetic"), 15, "tpye: synthetic");
  EXPECT_NE(errorOf(y).find("c.yaml:6: datasets[0].tpye: unknown key"), std::string::npos) << errorOf(y);
  y = kGood;
  y.replace(y.find("overlap: 5"), 10, "overlapp: 5");
  EXPECT_NE(errorOf(y).find("c.yaml:11: pipelines[0].params.overlapp: unknown option"), std::string::npos) << errorOf(y);
}

TEST(Config, WrongTypesNameKeyAndLine) {
  std::string y = kGood;
  y.replace(y.find("repeats: 2"), 10, "repeats: two");
  EXPECT_NE(errorOf(y).find("c.yaml:3: repeats: must be a whole number"), std::string::npos) << errorOf(y);
  y = kGood;
  y.replace(y.find("overlap: 5"), 10, "overlap: x");
  EXPECT_NE(errorOf(y).find("pipelines[0].params.overlap: must be a whole number"), std::string::npos) << errorOf(y);
  y = kGood;
  y.replace(y.find("alignment: se3"), 14, "alignment: sim4");
  EXPECT_NE(errorOf(y).find("c.yaml:13: evaluation.alignment"), std::string::npos) << errorOf(y);
  y = kGood;
  y.replace(y.find("matching: sequential"), 20, "matching: random");
  EXPECT_NE(errorOf(y).find("must be one of exhaustive, sequential"), std::string::npos) << errorOf(y);
}

TEST(Config, MissingPathsAndRequiredKeys) {
  const std::string y = "name: t\ndatasets:\n  - name: x\n    type: tum\n    path: /no/such/folder\npipelines:\n  - name: c\n    type: colmap\n";
  EXPECT_NE(errorOf(y).find("c.yaml:5: datasets[0].path: '/no/such/folder' does not exist"), std::string::npos) << errorOf(y);
  EXPECT_NE(errorOf("name: t\npipelines: []\n").find("datasets: must be a non-empty list"), std::string::npos);
  EXPECT_NE(errorOf("name: [unclosed\n").find("c.yaml:"), std::string::npos);
  std::string dup = kGood;
  dup.replace(dup.find("evaluation:"), 0, "  - name: colmap\n    type: colmap\n");
  EXPECT_NE(errorOf(dup).find("listed twice"), std::string::npos) << errorOf(dup);
}

TEST(Config, ModelTransform) {
  const std::string y = "name: t\ndatasets:\n  - name: x\n    type: tum\n    path: /tmp\n    model_transform: [1, 2, 3, 0, 0, 0, 1]\n"
                        "pipelines:\n  - name: c\n    type: colmap\n";
  const RunConfig c = parseConfig(y, "c.yaml");
  ASSERT_TRUE(c.datasets[0].model_transform.has_value());
  EXPECT_DOUBLE_EQ((*c.datasets[0].model_transform)[2], 3);
  std::string bad = y;
  bad.replace(bad.find("[1, 2, 3, 0, 0, 0, 1]"), 21, "[1, 2, 3]");
  EXPECT_NE(errorOf(bad).find("c.yaml:6: datasets[0].model_transform: must be [tx, ty, tz, qx, qy, qz, qw]"), std::string::npos) << errorOf(bad);
}

TEST(Config, EnvironmentExpansionInPaths) {
  setenv("BENCH_TEST_ROOT", "/tmp", 1);
  const std::string y = "name: t\ndatasets:\n  - name: x\n    type: tum\n    path: ${BENCH_TEST_ROOT}\npipelines:\n  - name: c\n    type: colmap\n";
  EXPECT_EQ(parseConfig(y, "c.yaml").datasets[0].path, "/tmp");
  const std::string z = "name: t\ndatasets:\n  - name: x\n    type: tum\n    path: ${BENCH_UNSET_VAR_X:-/tmp}\npipelines:\n  - name: c\n    type: colmap\n";
  EXPECT_EQ(parseConfig(z, "c.yaml").datasets[0].path, "/tmp");
}

}  // namespace
}  // namespace bench
