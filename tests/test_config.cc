// Config parsing: every error names the key and the line.
#include <gtest/gtest.h>

#include <regex>
#include <set>

#include "pipelines/pipeline_types.h"
#include "pipelines/registry.h"
#include "src/config/config.h"
#include "src/config/dataset_options.h"
#include "src/runner/plan.h"
#include "src/features/matching.h"
#include "src/features/surf.h"
#include "src/sfm/incremental.h"
#include "src/util/option_table.h"
#include "src/util/error.h"
#include "tests/test_paths.h"

namespace bench {
namespace {

std::string errorOf(const std::string& yaml) {
  return bench::errorOf<Error>([&] { parseConfig(yaml, "c.yaml"); });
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

// kGood with `from` replaced by `to` is refused with an error that holds `want`.
void expectConfigError(const std::string& from, const std::string& to, const std::string& want) {
  std::string y = kGood;
  ASSERT_NE(y.find(from), std::string::npos) << from;
  y.replace(y.find(from), from.size(), to);
  const std::string e = errorOf(y);
  EXPECT_NE(e.find(want), std::string::npos) << to << " -> " << e;
}

TEST(Config, ParsesAGoodConfig) {
  const RunConfig c = parseConfig(kGood, "c.yaml");
  EXPECT_EQ(c.name, "t");
  EXPECT_EQ(c.repeats, 2);
  ASSERT_EQ(c.datasets.size(), 1u);
  EXPECT_EQ(c.datasets[0].synthetic.frames, 10);
  // Generated data lives in a folder of its own per options (name-HASH).
  EXPECT_EQ(c.datasets[0].path.rfind("/tmp/bench-config-test/_data/corridor-", 0), 0u) << c.datasets[0].path;
  std::string other = kGood;
  other.replace(other.find("frames: 10"), 10, "frames: 11");
  EXPECT_NE(parseConfig(other, "c.yaml").datasets[0].path, c.datasets[0].path);
  EXPECT_EQ(c.pipelines[0].params["overlap"], 5);
  EXPECT_EQ(c.eval.alignment, Alignment::Se3);
  EXPECT_EQ(c.eval.rpe.unit, DeltaUnit::Meters);
  EXPECT_TRUE(c.eval.rpe.all_pairs);
}

// Each pipeline is checked once, when the config is read (#47 item 4): the matrix takes that
// check (requirements, tool versions) instead of making it again; a spec read back from JSON (a
// cell's) has none, and the matrix checks it then.
TEST(Config, EachPipelineIsCheckedOnceAndTheMatrixTakesThatCheck) {
  const RunConfig c = parseConfig(kGood, "c.yaml");
  ASSERT_FALSE(c.pipelines.empty());
  for (const PipelineSpec& p : c.pipelines) ASSERT_TRUE(p.checked) << p.name;
  const MatrixPipelines made = matrixPipelines(c);
  for (const PipelineSpec& p : c.pipelines) EXPECT_EQ(made.at(p.name).get(), p.checked.get()) << p.name;
  RunConfig back = c;
  for (PipelineSpec& p : back.pipelines) p = PipelineSpec::fromJson(p.toJson());
  EXPECT_FALSE(back.pipelines[0].checked);
  const MatrixPipelines again = matrixPipelines(back);
  ASSERT_TRUE(again.at(back.pipelines[0].name));
  EXPECT_NE(again.at(back.pipelines[0].name).get(), c.pipelines[0].checked.get());
}

// An external pipeline without its command means nothing: an error naming the key.
TEST(Config, AnExternalPipelineNeedsItsCommand) {
  EXPECT_TRUE(throwsWith([&] { checkPipeline("external", Params(nlohmann::json::object(), "pipelines[0].params")); },
                         "pipelines[0].params.command: is required: the shell command"))
      << "an external pipeline without a command was accepted";
  EXPECT_NO_THROW(checkPipeline("external", Params(nlohmann::json{{"command", "true"}}, "pipelines[0].params")));
}

// A synthetic dataset's scene sets the defaults of the other keys; an unknown scene names its line.
TEST(Config, SyntheticSceneDefaultsAndErrors) {
  std::string y = kGood;
  y.replace(y.find("{frames: 10, width: 64, height: 48}"), 35, "{scene: courtyard, frames: 20}");
  const RunConfig c = parseConfig(y, "c.yaml");
  EXPECT_EQ(c.datasets[0].synthetic.scene, "courtyard");
  EXPECT_EQ(c.datasets[0].synthetic.frames, 20);
  EXPECT_EQ(c.datasets[0].synthetic.width, 1920);  // the courtyard's own default
  EXPECT_NE(c.datasets[0].path, parseConfig(kGood, "c.yaml").datasets[0].path);
  y.replace(y.find("courtyard"), 9, "courtyrd");
  EXPECT_NE(errorOf(y).find("c.yaml:7: datasets[0].synthetic.scene: must be one of corridor, courtyard, ring, room, not 'courtyrd'"),
            std::string::npos)
      << errorOf(y);
}

// Every option the tables describe is one the pipeline reads, its default within its own range;
// a value out of the table's range is an error naming file:line:key.
TEST(Config, EveryDescribedOptionIsReadAndRangeErrorsNameTheKey) {
  for (const std::string& type : pipelineTypes()) {
    nlohmann::json all = nlohmann::json::object();
    for (const OptionInfo& o : pipelineOptions(type)) {
      if (o.type == "integer")
        all[o.key] = std::stoll(o.default_value);
      else if (o.type == "number")
        all[o.key] = std::stod(o.default_value);
      else if (o.type == "boolean")
        all[o.key] = o.default_value == "true";
      else
        all[o.key] = o.default_value == "(required)" || o.default_value == "\"\"" ? std::string(o.key == "command" || o.key == "binary" ? "x" : "")
                                                                                  : o.default_value;
      EXPECT_FALSE(o.doc.empty()) << type << "." << o.key;
    }
    // Options that belong to a step mean something only with the step on (the sfm pipeline refuses
    // refine_extent without refine_keypoints): every one of them at once, so the step is on.
    if (type == "sfm") all["refine_keypoints"] = true;
    EXPECT_NO_THROW(createPipeline(type, Params(all, "pipelines[0].params"))) << type << ": " << all.dump();
  }
  const std::string sfm =
      "name: t\ndatasets:\n  - name: x\n    type: tum\n    path: /usr\npipelines:\n  - name: s\n    type: sfm\n    params:\n      ratio: 0.7\n      octaves: 9\n";
  EXPECT_NE(errorOf(sfm).find("c.yaml:11: pipelines[0].params.octaves: octaves must be between 1 and 8, not 9"), std::string::npos) << errorOf(sfm);
  expectConfigError("frames: 10", "fps: 0", "c.yaml:7: datasets[0].synthetic.fps: fps must be above 0, not 0");
}

TEST(Config, UnknownKeysNameKeyAndLine) {
  expectConfigError("repeats", "repeets", "c.yaml:3: repeets: unknown key");
  expectConfigError("type: synthetic", "tpye: synthetic", "c.yaml:6: datasets[0].tpye: unknown key");
  expectConfigError("overlap: 5", "overlapp: 5", "c.yaml:11: pipelines[0].params.overlapp: unknown option");
}

TEST(Config, WrongTypesNameKeyAndLine) {
  expectConfigError("repeats: 2", "repeats: two", "c.yaml:3: repeats: must be a whole number");
  expectConfigError("overlap: 5", "overlap: x", "pipelines[0].params.overlap: must be a whole number");
  expectConfigError("alignment: se3", "alignment: sim4", "c.yaml:13: evaluation.alignment");
  expectConfigError("matching: sequential", "matching: random", "must be one of exhaustive, sequential");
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
  const std::string y =
      "name: t\ndatasets:\n  - name: x\n    type: tum\n    path: /usr\n    model_transform: [1, 2, 3, 0, 0, 0, 1]\n"
      "pipelines:\n  - name: c\n    type: colmap\n";
  const RunConfig c = parseConfig(y, "c.yaml");
  ASSERT_TRUE(c.datasets[0].model_transform.has_value());
  EXPECT_DOUBLE_EQ((*c.datasets[0].model_transform)[2], 3);
  std::string bad = y;
  bad.replace(bad.find("[1, 2, 3, 0, 0, 0, 1]"), 21, "[1, 2, 3]");
  EXPECT_NE(errorOf(bad).find("c.yaml:6: datasets[0].model_transform: must be [tx, ty, tz, qx, qy, qz, qw]"), std::string::npos) << errorOf(bad);
}

TEST(Config, EnvironmentExpansionInPaths) {
  setenv("BENCH_TEST_ROOT", "/usr", 1);
  const std::string y = "name: t\ndatasets:\n  - name: x\n    type: tum\n    path: ${BENCH_TEST_ROOT}\npipelines:\n  - name: c\n    type: colmap\n";
  EXPECT_EQ(parseConfig(y, "c.yaml").datasets[0].path, "/usr");
  const std::string z =
      "name: t\ndatasets:\n  - name: x\n    type: tum\n    path: ${BENCH_UNSET_VAR_X:-/usr}\npipelines:\n  - name: c\n    type: colmap\n";
  EXPECT_EQ(parseConfig(z, "c.yaml").datasets[0].path, "/usr");
}

// The SURF and matching options are declared once (SurfOptions::table(), MatchOptions::table())
// and included by every pipeline that exposes them: the same row, range and doc in each.
TEST(OptionTableInclude, SharedRowsAreDeclaredOnce) {
  auto row = [](const std::vector<OptionInfo>& rows, const std::string& key) {
    for (const OptionInfo& o : rows)
      if (o.key == key) return o;
    return OptionInfo{};
  };
  const std::vector<OptionInfo> surf = SurfOptions::table().describe(SurfOptions());
  for (const char* type : {"sfm", "rgbd"})
    for (const char* key : {"hessian_threshold", "octaves", "upright", "max_keypoints"}) {
      const OptionInfo a = row(pipelineOptions(type), key), b = row(surf, key);
      EXPECT_EQ(a.doc, b.doc) << type << "." << key;
      EXPECT_EQ(a.range, b.range) << type << "." << key;
      EXPECT_FALSE(a.doc.empty()) << type << "." << key;
    }
  EXPECT_EQ(row(pipelineOptions("rgbd"), "ratio").doc, row(MatchOptions::table().describe(MatchOptions()), "ratio").doc);
  EXPECT_TRUE(row(pipelineOptions("rgbd"), "extended").key.empty());  // only the rows a pipeline includes
  // Read through the including table: the part's own range, the pipeline's key.
  EXPECT_THROW(createPipeline("rgbd", Params(nlohmann::json{{"octaves", 9}}, "params")), Error);
  struct Holder {
    SurfOptions surf;
  };
  EXPECT_THROW(OptionTable<Holder>().include(
                   SurfOptions::table(), std::function<SurfOptions&(Holder&)>([](Holder& h) -> SurfOptions& { return h.surf; }), {"no_such_option"}),
               std::logic_error);
  Holder h;
  const OptionTable<Holder> t = OptionTable<Holder>().include(
      SurfOptions::table(), std::function<SurfOptions&(Holder&)>([](Holder& x) -> SurfOptions& { return x.surf; }), {"octaves"});
  Params p(nlohmann::json{{"octaves", 2}}, "params");
  t.read(p, h);
  EXPECT_EQ(h.surf.octaves, 2);
}

// A numerics struct's validate() is its table's check (plus the rules across fields): a value out
// of range throws OptionError naming the option, and Params::failCheck gives that option's
// file:line, not the longest option name it finds in the message.
TEST(OptionTableCheck, ValidateNamesTheOptionItsTableRefuses) {
  IncrementalOptions m;
  m.local_ba_iterations = 0;
  try {
    m.validate();
    FAIL();
  } catch (const OptionError& e) {
    EXPECT_EQ(e.key(), "local_ba_iterations");
    EXPECT_STREQ(e.what(), "sfm: local_ba_iterations must be at least 1, not 0");
  }
  MatchOptions mo;
  mo.ratio = 0;  // the table says (0, 1]
  EXPECT_THROW(mo.validate(), OptionError);
  SurfOptions so;
  so.keep = "largest-ish";
  EXPECT_THROW(so.validate(), OptionError);
  EXPECT_NO_THROW(IncrementalOptions().validate());
  // A message that names a longer option than the one refused: the key decides, not the text.
  const Params p(nlohmann::json{{"min_track_length", 3}, {"min_track_length_extra", 1}}, "pipelines[0].params",
                 {{"min_track_length", {"c.yaml", 7}}, {"min_track_length_extra", {"c.yaml", 8}}});
  try {
    p.failCheck(OptionError("min_track_length", "sfm: min_track_length must be at least 2 (see min_track_length_extra)"));
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()).rfind("c.yaml:7: pipelines[0].params.min_track_length: ", 0), 0u) << e.what();
  }
}

// A dataset entry is read by its table (src/config/dataset_options.cc): every key a row, each
// error at the key's own line, and `bench params dataset` lists exactly the keys it reads.
// A text key is text as written (a dataset called 01 is not the number 1), and a key that is
// missing is named at its block's line.
TEST(DatasetKeys, TextIsAsWrittenAndAMissingKeyIsAtItsEntrysLine) {
  std::string y = kGood;
  y.replace(y.find("name: corridor"), 14, "name: 01");
  EXPECT_EQ(parseConfig(y, "c.yaml").datasets[0].name, "01");
  expectConfigError("  - name: corridor\n    type: synthetic\n", "  - type: synthetic\n", "c.yaml:5: datasets[0].name: is required");
  expectConfigError("type: colmap", "type: external", "c.yaml:11: pipelines[0].params.command: is required");
}

TEST(DatasetKeys, EachKeyIsARowAndItsErrorsNameItsLine) {
  auto errorWith = [](const std::string& extra) {
    std::string y = kGood;
    y.replace(y.find("    synthetic:"), 0, extra);
    return errorOf(y);
  };
  EXPECT_NE(errorWith("    resize: 5\n").find("c.yaml:7: datasets[0].resize: must be above 0 and at most 4, not 5"), std::string::npos)
      << errorWith("    resize: 5\n");
  EXPECT_NE(errorWith("    resize: 0\n").find("c.yaml:7: datasets[0].resize:"), std::string::npos);
  EXPECT_NE(errorWith("    max_diff: -1\n").find("c.yaml:7: datasets[0].max_diff: must be above 0, not -1"), std::string::npos)
      << errorWith("    max_diff: -1\n");
  EXPECT_NE(errorWith("    intrinsics: [500, 500, 0, 240]\n").find("c.yaml:7: datasets[0].intrinsics: must be four positive numbers"),
            std::string::npos);
  EXPECT_NE(errorWith("    stride: 0\n").find("c.yaml:7: datasets[0].stride: must be between 1 and"), std::string::npos);
  EXPECT_NE(errorWith("    source: no/such\n").find("c.yaml:7: datasets[0].source:"), std::string::npos);
  EXPECT_NE(errorWith("    strid: 2\n").find("c.yaml:7: datasets[0].strid: unknown key"), std::string::npos);
  std::set<std::string> keys;
  for (const OptionInfo& o : describeDatasetOptions()) {
    EXPECT_FALSE(o.doc.empty()) << o.key;
    EXPECT_TRUE(keys.insert(o.key).second) << o.key << " twice";
  }
  for (const char* k : {"name", "type", "path", "source", "frames", "stride", "resize", "intrinsics", "max_diff", "reference_mesh", "model",
                        "model_transform", "georef", "synthetic", "perturb", "perturb_mode"})
    EXPECT_TRUE(keys.count(k)) << k;
  EXPECT_EQ(keys.size(), 16u);
  // Rows read in order: a path with a source is refused whichever comes first in the file.
  EXPECT_NE(errorWith("    path: /usr\n    source: tum/fr1_xyz\n").find("give source (a catalogue entry) or path, not both"), std::string::npos);
}

// Values that parse but would be truncated, overflow or mean nothing are errors naming
// file:line:key (integrity #6).
TEST(Config, OutOfRangeValuesNameFileLineAndKey) {
  expectConfigError("repeats: 2", "repeats: 4294967297", "c.yaml:3: repeats: must be between 1 and 10000");
  expectConfigError("repeats: 2", "repeats: 2\nseed: -1", "c.yaml:4: seed: must be between 0 and");
  expectConfigError("repeats: 2", "repeats: 2\ntimeout: .inf", "c.yaml:4: timeout: must be a number, not '.inf'");
  expectConfigError("repeats: 2", "repeats: 2\ntimeout: 1e999", "c.yaml:4: timeout: must be a number");
  expectConfigError("repeats: 2", "repeats: 2\ntimeout: nan", "c.yaml:4: timeout: must be a finite number");
  expectConfigError("repeats: 2", "repeats: 2\nthreads: 100000", "c.yaml:4: threads: must be between 0 and");
  expectConfigError("output: /tmp/bench-config-test", "output: ''", "c.yaml:2: output: must name a folder");
  expectConfigError("    synthetic:", "    frames: [0, 1e30]\n    synthetic:", "datasets[0].frames: must be a list of whole numbers");
  expectConfigError("    synthetic:", "    frames: [0, 3.7]\n    synthetic:", "datasets[0].frames: must be a list of whole numbers");
  expectConfigError("overlap: 5", "overlap: 4294967297", "pipelines[0].params.overlap: must be between -2147483648 and 2147483647");
  expectConfigError("alignment: se3", "alignment: se3\n  n_to_align: 3.7", "evaluation.n_to_align: must be a whole number");
  // A range error of a pipeline's own check names the option and its line.
  std::string sfm =
      "name: t\ndatasets:\n  - name: x\n    type: tum\n    path: /usr\npipelines:\n  - name: s\n    type: sfm\n"
      "    params:\n      local_ba_iterations: 0\n";
  EXPECT_NE(errorOf(sfm).find("c.yaml:10: pipelines[0].params.local_ba_iterations: "), std::string::npos) << errorOf(sfm);
}

// Text that is not UTF-8 could be read but never written into a run's JSON: refused at its line
// (found by fuzz_config: the message of a bad `frames:` value threw while it was written).
TEST(Config, TextThatIsNotUtf8IsRefusedAtItsLine) {
  // A value, a value in a list, a key: each (from, to, the error) on kGood.
  const char* cases[][3] = {{"name: corridor", "name: corridor\xff", "c.yaml:5: 'corridor?' is not UTF-8 text"},
                            {"frames: 10", "frames: [\xff, 9]", "c.yaml:7: '?' is not UTF-8 text"},
                            {"repeats: 2", "repeats: 2\nre\xfe: 1", "c.yaml:4: the key 're?' is not UTF-8 text"}};
  for (const auto& c : cases) expectConfigError(c[0], c[1], c[2]);
}

TEST(Config, DuplicateKeysAndAliasBombsAreRefused) {
  expectConfigError("repeats: 2", "repeats: 2\nrepeats: 3", "c.yaml:4: key 'repeats' is given twice in one mapping (first at line 3)");
  // A "billion laughs": nine levels of nine aliases each.
  std::string bomb = "a0: &a0 [x, x, x, x, x, x, x, x, x]\n";
  for (int i = 1; i < 9; ++i) {
    bomb += "a" + std::to_string(i) + ": &a" + std::to_string(i) + " [";
    for (int k = 0; k < 9; ++k) bomb += std::string(k ? ", " : "") + "*a" + std::to_string(i - 1);
    bomb += "]\n";
  }
  bomb += "name: t\n";
  EXPECT_NE(errorOf(bomb).find("c.yaml: the config expands to more than"), std::string::npos) << errorOf(bomb);
}

TEST(Config, UnsetVariablesAreErrorsAndDefaultsNest) {
  unsetenv("BENCH_UNSET_A");
  unsetenv("BENCH_UNSET_B");
  const std::string head = "name: t\ndatasets:\n  - name: x\n    type: tum\n    path: ";
  const std::string tail = "\npipelines:\n  - name: c\n    type: colmap\n";
  EXPECT_NE(errorOf(head + "${BENCH_UNSET_A}/out" + tail).find("c.yaml:5: datasets[0].path: ${BENCH_UNSET_A} is not set"), std::string::npos)
      << errorOf(head + "${BENCH_UNSET_A}/out" + tail);
  EXPECT_EQ(parseConfig(head + "${BENCH_UNSET_A:-${BENCH_UNSET_B:-/usr}}" + tail, "c.yaml").datasets[0].path, "/usr");
  setenv("BENCH_UNSET_B", "/usr/share", 1);
  EXPECT_EQ(parseConfig(head + "${BENCH_UNSET_A:-${BENCH_UNSET_B:-/usr}}" + tail, "c.yaml").datasets[0].path, "/usr/share");
  unsetenv("BENCH_UNSET_B");
  const std::string out = "name: t\noutput: ${BENCH_UNSET_A}/o\ndatasets:\n  - name: x\n    type: tum\n    path: /usr" + tail;
  EXPECT_NE(errorOf(out).find("c.yaml:2: output: ${BENCH_UNSET_A} is not set"), std::string::npos) << errorOf(out);
}

TEST(Config, ResultsNeverGoIntoADatasetFolder) {
  const std::string y =
      "name: t\noutput: /tmp/bench-config-ds/results\ndatasets:\n  - name: x\n    type: tum\n    path: /tmp\n"
      "pipelines:\n  - name: c\n    type: colmap\n";
  EXPECT_NE(errorOf(y).find("c.yaml:2: output: the results would be written into dataset 'x'"), std::string::npos) << errorOf(y);
}

TEST(Config, ZeroQuaternionInModelTransformIsAnError) {
  const std::string y =
      "name: t\ndatasets:\n  - name: x\n    type: tum\n    path: /usr\n    model_transform: [1, 2, 3, 0, 0, 0, 0]\n"
      "pipelines:\n  - name: c\n    type: colmap\n";
  EXPECT_NE(errorOf(y).find("c.yaml:6: datasets[0].model_transform: quaternion (0 0 0 0) has norm 0"), std::string::npos) << errorOf(y);
}

}  // namespace
}  // namespace bench

namespace bench {
namespace {

// The evaluation options come from one table (src/io/eval_options.h): the JSON a run keeps is the
// one runs were made with before the table (their identity, and --resume, depend on it), every
// option round-trips, and range errors name file:line and the key, nested ones included.
TEST(EvalOptionTable, JsonIsTheRunsIdentityAndEveryOptionRoundTrips) {
  EXPECT_EQ(evalOptionsToJson(EvalOptions()).dump(),
            R"({"alignment":"sim3","association":"evo","kitti_segments":false,"max_diff":0.01,"n_to_align":-1,)"
            R"("rpe":{"all_pairs":false,"delta":1.0,"rel_tol":0.1,"unit":"frames"}})");
  EvalOptions o;
  o.alignment = Alignment::Se3;
  o.rotation_fit = RotationFit::Orientations;
  o.rotation_offset = RotationOffset::Estimate;
  o.robust.threshold = 0.2;
  o.time_offset = EvalOptions::TimeOffset::Given;
  o.time_offset_s = -0.25;
  o.offset_range = 2;
  o.relative_lengths = {1, 2.5};
  o.pose_auc = o.kitti_segments = o.rpe.all_pairs = true;
  o.completeness = false;  // on by default
  o.auc_thresholds_m = {0.1};
  o.auc_thresholds_deg = {3, 6};
  o.coverage_thresholds_m = {0.02};
  o.n_to_align = 7;
  o.association = AssociationMode::Tum;
  o.max_diff = 0.02;
  o.rpe.delta = 2;
  o.rpe.unit = DeltaUnit::Meters;
  o.rpe.rel_tol = 0.3;
  const nlohmann::json j = evalOptionsToJson(o);
  EXPECT_EQ(j.dump(),
            R"({"align_rotation":"orientations","alignment":"se3","association":"tum","completeness":false,"coverage_thresholds_m":[0.02],)"
            R"("kitti_segments":true,"max_diff":0.02,"n_to_align":7,"offset_range":2.0,"pose_auc":true,"pose_auc_thresholds_deg":[3.0,6.0],)"
            R"("pose_auc_thresholds_m":[0.1],"relative_lengths":[1.0,2.5],"robust_threshold":0.2,"rotation_offset":"estimate",)"
            R"("rpe":{"all_pairs":true,"delta":2.0,"rel_tol":0.3,"unit":"m"},"time_offset":"-0.25"})");
  EXPECT_EQ(evalOptionsToJson(evalOptionsFromJson(j)), j);
  // Each option on its own, read back from the JSON, changes that option only.
  const nlohmann::json all = evalOptionTable().toJson(o);
  for (const OptionInfo& e : evalOptionTable().describe(EvalOptions())) {
    const nlohmann::json::json_pointer at("/" + std::regex_replace(e.key, std::regex("\\."), "/"));
    nlohmann::json one = evalOptionsToJson(EvalOptions()), want = evalOptionTable().toJson(EvalOptions());
    one[at] = want[at] = all[at];
    EXPECT_EQ(evalOptionTable().toJson(evalOptionsFromJson(one)), want) << e.key;
  }
  nlohmann::json a = evalOptionsToJson(EvalOptions());
  a["relative_lengths"] = "auto";
  EXPECT_TRUE(evalOptionsFromJson(a).relative_lengths_auto);
}

TEST(EvalOptionTable, ConfigErrorsNameFileLineAndKey) {
  auto errorWith = [](const std::string& evaluation) {
    std::string y = kGood;
    y.replace(y.find("evaluation:"), std::string::npos, "evaluation:\n" + evaluation);
    return errorOf(y);
  };
  EXPECT_NE(errorWith("  offset_range: 0\n").find("c.yaml:13: evaluation.offset_range: offset_range must be above 0, not 0"), std::string::npos)
      << errorWith("  offset_range: 0\n");
  const std::string nested = errorWith("  alignment: se3\n  rpe:\n    delta: 1\n    rel_tol: -1\n");
  EXPECT_NE(nested.find("c.yaml:16: evaluation.rpe.rel_tol: rpe.rel_tol must be at least 0, not -1"), std::string::npos) << nested;
  const std::string typo = errorWith("  rpe:\n    dleta: 1\n");
  EXPECT_NE(typo.find("c.yaml:14: evaluation.rpe.dleta: unknown key (known: delta, unit, all_pairs, rel_tol)"), std::string::npos) << typo;
  const std::string frames = errorWith("  rpe: {delta: 1.5}\n");
  EXPECT_NE(frames.find("c.yaml:13: evaluation.rpe.delta: rpe.delta in frames must be a whole number"), std::string::npos) << frames;
  const std::string across = errorWith("  alignment: none\n  alignment_robust: ransac\n");
  EXPECT_NE(across.find("c.yaml:14: evaluation.alignment_robust: alignment_robust needs an alignment"), std::string::npos) << across;
  const std::string list = errorWith("  pose_auc_thresholds_m: [0.1, -2]\n");
  EXPECT_NE(list.find("c.yaml:13: evaluation.pose_auc_thresholds_m: pose_auc_thresholds_m must be positive numbers, not -2"), std::string::npos)
      << list;
  const RunConfig c = parseConfig(std::string(kGood).replace(std::string(kGood).find("evaluation:"), std::string::npos,
                                                             "evaluation:\n  time_offset: 0.5\n  relative_lengths: auto\n"),
                                  "c.yaml");
  EXPECT_EQ(c.eval.time_offset, EvalOptions::TimeOffset::Given);
  EXPECT_EQ(c.eval.time_offset_s, 0.5);
  EXPECT_TRUE(c.eval.relative_lengths_auto);
}

}  // namespace
}  // namespace bench

namespace bench {
namespace {

// An option of the SURF detector given with detector: sift would be read and mean nothing.
TEST(Config, SurfOptionsWithSiftAreErrors) {
  const std::string sfm =
      "name: t\ndatasets:\n  - name: x\n    type: tum\n    path: /usr\npipelines:\n  - name: s\n    type: sfm\n"
      "    params:\n      detector: sift\n      octaves: 3\n";
  EXPECT_NE(errorOf(sfm).find("c.yaml:11: pipelines[0].params.octaves: octaves is an option of the SURF detector"), std::string::npos)
      << errorOf(sfm);
}

}  // namespace
}  // namespace bench
