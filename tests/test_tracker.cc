// The model-aided tracker: initialisation files and PnP, the aiding logic with a stand-in model
// tracker on a generated sequence (losses counted, resets and corrections happen), and the three
// modes end to end with ViSP on a short synthetic corridor, on Castle-simu and on mbt/cube
// (visp-images-data; skipped with a message when the package is absent).
#include <gtest/gtest.h>

#include <filesystem>
#include <random>

#include "datasets/images.h"
#include "datasets/dataset.h"
#include "datasets/loaders/registry.h"
#include "datasets/synthetic/generator.h"
#include "src/tracker/initial_pose.h"
#include "src/tracker/model_aided.h"
#include "src/util/subprocess.h"
#include "src/util/text.h"
#include "tests/option_errors.h"
#include "tests/test_cli.h"
#include "tests/test_data.h"
#include "tests/test_paths.h"

namespace bench {
namespace {
namespace fs = std::filesystem;

const std::string kVisp = "/usr/share/visp-images-data/ViSP-images";

TEST(TrackerInit, PnpFromInitPointsRecoversThePose) {
  const Intrinsics K{600, 610, 320, 240};
  const Pose truth = poseFromQuaternion(Vec3(0.3, -0.1, -1.2), 0.05, -0.1, 0.02, 0.99);  // camera-to-world
  const std::string d = scratchDir("tracker-init");
  const std::vector<Vec3> pts = {{0, 0, 0}, {0.5, 0, 0}, {0.5, 0.4, 0.1}, {0, 0.4, 0.3}, {0.2, 0.2, 0.5}};
  std::string init = "# points of the model\n" + std::to_string(pts.size()) + "   # count\n", px = "# u v\n";
  const Pose cw = inverseRigid(truth);
  for (const Vec3& p : pts) {
    init += std::to_string(p.x()) + " " + std::to_string(p.y()) + " " + std::to_string(p.z()) + "  # a point\n";
    const Eigen::Vector2d uv = K.project(cw.block<3, 3>(0, 0) * p + cw.block<3, 1>(0, 3));
    char b[64];
    std::snprintf(b, sizeof b, "%.3f %.3f\n", uv.x(), uv.y());
    px += b;
  }
  const auto world = readVispInitPoints(writeText(d, "m.init", init));
  const auto pixels = readPixelPoints(writeText(d, "m.0.px", px));
  const PnpInit r = solveInitialPose(world, pixels, K, "m.init");
  EXPECT_LT((r.world_from_cam.block<3, 1>(0, 3) - truth.block<3, 1>(0, 3)).norm(), 1e-3);
  EXPECT_LT(rotationAngle(r.world_from_cam.block<3, 3>(0, 0).transpose() * truth.block<3, 3>(0, 0)), 1e-3);
  EXPECT_LT(r.rms_px, 0.01);

  // Bad input: too few points, counts that differ, points that do not match the pixels.
  EXPECT_NE(errorOf([&] {
              readVispInitPoints(writeText(d, "few.init", "3\n0 0 0\n1 0 0\n0 1 0\n"));
            }).find("few.init:1: 3 points: the initial pose needs at least 4"),
            std::string::npos);
  EXPECT_NE(errorOf([&] { readVispInitPoints(writeText(d, "short.init", "4\n0 0 0\n1 0 0\n0 1 0\n")); }).find("found fewer"), std::string::npos);
  EXPECT_NE(errorOf([&] { readPixelPoints(writeText(d, "bad.px", "1 2\n3 x\n")); }).find("bad.px:2: 'x' is not a number"), std::string::npos);
  std::vector<Eigen::Vector2d> shuffled = pixels;
  std::swap(shuffled[0], shuffled[3]);
  std::swap(shuffled[1], shuffled[4]);
  EXPECT_NE(errorOf([&] { solveInitialPose(world, shuffled, K, "m.init"); }).find("do not match"), std::string::npos);
  shuffled.pop_back();
  EXPECT_NE(errorOf([&] { solveInitialPose(world, shuffled, K, "m.init"); }).find("5 3D points but 4 pixel positions"), std::string::npos);
}

TEST(TrackerInit, VispCubeFilesAgree) {
  if (!fs::exists(kVisp + "/mbt/cube.init")) GTEST_SKIP() << "visp-images-data is not installed (scripts/install-deps.sh installs it)";
  // The .0.pos pose ViSP ships and the PnP pose from cube.init and hand-clicked pixels agree.
  const Pose from_pos = readVispPosePose(kVisp + "/mbt/cube.0.pos");
  const Intrinsics K{547.7367575, 542.0744058, 338.7036994, 234.5083345};
  const PnpInit pnp = solveInitialPose(readVispInitPoints(kVisp + "/mbt/cube.init"),
                                       readPixelPoints(std::string(BENCH_SOURCE_DIR) + "/configs/tracker/cube.0.px"), K, "cube");
  EXPECT_LT((pnp.world_from_cam.block<3, 1>(0, 3) - from_pos.block<3, 1>(0, 3)).norm(), 0.01);
  EXPECT_LT(pnp.rms_px, 1.0);
}

// A stand-in model tracker: the ground-truth pose, except on frames where the "model is out of
// view" (a failure like ViSP's exception) or where it "converges on the wrong edges" (a pose
// 30 cm off with a good-looking projection error).
class FakeModelTracker : public FrameModelTracker {
 public:
  FakeModelTracker(std::vector<Pose> gt, std::vector<int> out_of_view, std::vector<int> astray)
      : gt_(std::move(gt)), out_(std::move(out_of_view)), astray_(std::move(astray)) {}
  void setPose(const cv::Mat&, const Pose&) override { ++set_pose_calls; }
  ModelTrackResult track(const cv::Mat&, const cv::Mat&) override {
    const int i = ++frame_;
    ModelTrackResult r;
    if (std::find(out_.begin(), out_.end(), i) != out_.end()) {
      r.failure = "ViSP: no visible face";
      return r;
    }
    r.ok = true;
    r.world_from_cam = gt_[static_cast<std::size_t>(i)];
    if (std::find(astray_.begin(), astray_.end(), i) != astray_.end()) r.world_from_cam(0, 3) += 0.3;
    r.projection_error_deg = 5;
    r.features = 200;
    r.residual = 0.01;
    return r;
  }
  int set_pose_calls = 0;

 private:
  std::vector<Pose> gt_;
  std::vector<int> out_, astray_;
  int frame_ = 0;
};

struct Sequence {
  Dataset data;
  std::vector<Pose> gt;
};

const Sequence& corridorSequence() {
  static const Sequence s = [] {
    Sequence q;
    SyntheticOptions o;
    o.frames = 30;
    o.width = 320;
    o.height = 240;
    o.focal = 262.5;
    q.data = generatedCorridor("tracker-seq", o);
    for (const Frame& f : q.data.frames) q.gt.push_back(*f.gt);
    return q;
  }();
  return s;
}

std::vector<TrackedFrame> runAided(TrackMode mode, FakeModelTracker* model, TrackStats* stats) {
  const Sequence& s = corridorSequence();
  const Intrinsics K = s.data.K;
  std::unique_ptr<RgbdOdometry> vo;
  if (mode != TrackMode::ModelOnly) vo = std::make_unique<RgbdOdometry>(K, RgbdOdometryOptions(), 1u);
  ModelAidedTracker t(mode, mode == TrackMode::VoOnly ? nullptr : model, vo.get(), LossThresholds());
  for (std::size_t i = 0; i < s.data.frames.size(); ++i) {
    const cv::Mat gray = loadGray(s.data, i), depth = loadDepth(s.data, i);
    if (i == 0)
      t.start(s.data.frames[i].stamp, gray, depth, s.gt[0]);
    else
      t.step(s.data.frames[i].stamp, gray, depth);
  }
  t.finish();
  *stats = t.stats();
  return t.frames();
}

double err(const Pose& a, const Pose& b) { return (a.block<3, 1>(0, 3) - b.block<3, 1>(0, 3)).norm(); }

TEST(ModelAided, OdometryCarriesThePoseAndTheModelCorrectsIt) {
  const Sequence& s = corridorSequence();
  FakeModelTracker model(s.gt, {10, 11, 12, 13, 14, 20, 21}, {25});
  TrackStats st;
  const std::vector<TrackedFrame> f = runAided(TrackMode::ModelVo, &model, &st);
  ASSERT_EQ(f.size(), 30u);
  for (int i : {10, 11, 12, 13, 14, 20, 21, 25}) EXPECT_EQ(f[i].status, TrackStatus::Aided) << i;
  for (int i : {1, 9, 15, 19, 22, 24, 26, 29}) EXPECT_EQ(f[i].status, TrackStatus::Model) << i;
  EXPECT_NE(f[10].why.find("no visible face"), std::string::npos) << f[10].why;
  EXPECT_NE(f[25].why.find("from the odometry's prediction"), std::string::npos) << f[25].why;  // the wrong convergence is caught
  EXPECT_EQ(st.lost, 0);
  EXPECT_EQ(st.losses, 3);       // at frames 10, 20 and 25
  EXPECT_EQ(st.corrections, 3);  // at frames 15, 22 and 26
  EXPECT_TRUE(f[15].corrected && f[22].corrected && f[26].corrected);
  EXPECT_EQ(st.resets, st.model - 1);  // every model-tracked frame after the first resets the odometry
  // Aided frames stay close to the truth: the odometry chained from the last model pose.
  for (int i : {10, 12, 14, 20, 21, 25}) EXPECT_LT(err(f[i].world_from_cam, s.gt[i]), 0.03) << i;
  EXPECT_GT(model.set_pose_calls, 25);  // the odometry's pose is the model tracker's prediction
}

TEST(ModelAided, ModesSideBySide) {
  const Sequence& s = corridorSequence();
  TrackStats st;
  FakeModelTracker model_only(s.gt, {10, 11, 12}, {});
  const auto a = runAided(TrackMode::ModelOnly, &model_only, &st);
  EXPECT_EQ(st.lost, 3);  // without odometry the out-of-view frames are lost, never invented
  EXPECT_EQ(st.losses, 1);
  EXPECT_EQ(st.corrections, 0);
  EXPECT_EQ(a[11].status, TrackStatus::Lost);
  EXPECT_EQ(a[13].status, TrackStatus::Model);
  const auto b = runAided(TrackMode::VoOnly, nullptr, &st);
  EXPECT_EQ(st.aided, 30);
  EXPECT_EQ(st.losses, 0);
  EXPECT_EQ(st.resets, 0);
  EXPECT_LT(err(b[29].world_from_cam, s.gt[29]), 0.05);
  EXPECT_NE(errorOf([&] { ModelAidedTracker(TrackMode::ModelVo, nullptr, nullptr, LossThresholds()); }).find("needs a model tracker"),
            std::string::npos);
}

double ate(const nlohmann::json& m) { return m["eval"]["ape"]["translation_m"]["rmse"].get<double>(); }

// `bench run` on a config t in d (results in d/results) of these datasets and pipelines (YAML
// list items), evaluated without an alignment: the model gives the frame.
CliRun runUnaligned(const std::string& d, const std::string& datasets, const std::string& pipelines) {
  const std::string cfg = writeText(
      d, "t.yaml", "name: t\noutput: " + d + "/results\ndatasets:\n" + datasets + "pipelines:\n" + pipelines + "evaluation: {alignment: none}\n");
  return bench({"run", "--quiet", "--jobs", "2", cfg}, d + "/log.txt");
}

TEST(TrackerPipeline, ThreeModesOnAShortCorridor) {
  const std::string d = scratchDir("tracker-modes");
  const CliRun r =
      runUnaligned(d, "  - {name: corridor, type: synthetic, path: " + d + "/data, synthetic: {frames: 120, width: 640, height: 480, seed: 1}}\n",
                   "  - {name: model-only, type: tracker, params: {mode: model-only, features: edge+klt+depth}}\n"
                   "  - {name: vo-only, type: tracker, params: {mode: vo-only}}\n"
                   "  - {name: model+vo, type: tracker, params: {mode: model+vo, features: edge+klt+depth, max_jump: 0.02}}\n");
  ASSERT_EQ(r.code, 0) << r.output;
  const std::string runs = d + "/results/t/runs/corridor/";
  const auto mo = metrics(runs + "model-only/rep-0"), vo = metrics(runs + "vo-only/rep-0"), mv = metrics(runs + "model+vo/rep-0");
  EXPECT_EQ(mv["extra"]["lost"], 0);
  EXPECT_EQ(mv["frames"]["estimated"], 120);
  EXPECT_GE(mv["extra"]["model_tracked"].get<int>(), 110);
  EXPECT_EQ(vo["extra"]["aided"], 120);
  EXPECT_GT(mo["extra"]["losses"].get<int>(), 0) << mo["extra"].dump();  // the model alone is lost in the corridor
  // The model's aiding: 2.99 against 7.32 mm with the keypoint odometry; 3.25 against 6.07 since
  // the odometry's motions are aligned with depth (depth_align, the rgbd default: #46).
  EXPECT_LE(ate(mv), 0.6 * ate(vo)) << "model+vo " << ate(mv) << " vo-only " << ate(vo);
  EXPECT_LT(ate(mv), ate(mo));
  // The per-frame times add up: the model's share of a frame is part of the whole frame.
  EXPECT_GT(mv["extra"]["model_ms_per_frame"].get<double>(), 0.0);
  EXPECT_LE(mv["extra"]["model_ms_per_frame"].get<double>(), mv["extra"]["ms_per_frame"].get<double>());
  // The map measured against the corridor mesh, and on it (the tracker's own map of a 3 mm track).
  ASSERT_TRUE(mv.contains("c2m")) << "the map is measured against the corridor mesh";
  EXPECT_GT(mv["c2m"]["points"].get<int>(), 1000);
  EXPECT_GT(mv["c2m"]["within"][0]["share"].get<double>(), 0.9) << mv["c2m"].dump();
  EXPECT_TRUE(fs::exists(runs + "model+vo/rep-0/tracking.txt"));
  EXPECT_EQ(nlohmann::json::parse(readFile(runs + "model+vo/rep-0/versions.json"))["visp"], "3.5.0");
  // The tables show what the aiding buys.
  const std::string summary = readFile(d + "/results/t/summary.md");
  const std::size_t at = summary.find("## Model-aided tracking");
  ASSERT_NE(at, std::string::npos) << summary;
  EXPECT_NE(summary.find("| corridor | model+vo | 1.000 | 0.0 ", at), std::string::npos) << summary.substr(at);
  EXPECT_NE(summary.find("Corrections by the model", at), std::string::npos);
}

TEST(TrackerPipeline, CastleSimuAndCube) {
  if (!fs::exists(kVisp + "/mbt-depth/Castle-simu/Images")) GTEST_SKIP() << "visp-images-data is not installed (scripts/install-deps.sh)";
  const std::string d = scratchDir("tracker-castle");
  const CliRun r = runUnaligned(d,
                                "  - {name: castle, type: castle, reference_mesh: " + std::string(BENCH_SOURCE_DIR) +
                                    "/configs/tracker/castle-scene.cao}\n"
                                    "  - {name: cube, type: visp-mbt, path: " +
                                    kVisp + "/mbt/cube}\n",
                                "  - {name: model-only, type: tracker, only: [castle], params: {mode: model-only}}\n"
                                "  - {name: model+vo, type: tracker, only: [castle], params: {mode: model+vo}}\n"
                                "  - {name: cube, type: tracker, only: [cube], params: {mode: model-only, features: edge+klt, init: points, "
                                "init_points: cube.init, init_pixels: " +
                                    std::string(BENCH_SOURCE_DIR) +
                                    "/configs/tracker/cube.0.px, xml: cube.xml}}\n"
                                    "  - {name: cube-wrl, type: tracker, only: [cube], params: {mode: model-only, model: cube.wrl, init: pose_file, "
                                    "init_pose_file: cube.0.pos, xml: cube.xml}}\n");
  ASSERT_EQ(r.code, 0) << r.output;
  for (const char* mode : {"model-only", "model+vo"}) {
    const auto m = metrics(d + "/results/t/runs/castle/" + mode + "/rep-0");
    EXPECT_EQ(m["extra"]["model_tracked"], 40) << mode;  // every frame tracked on the model
    EXPECT_LT(ate(m), 0.015) << mode;                    // the regression bound (1.06 / 0.97 cm measured)
    // The fused map in the model's frame against the castle and its cube (Table-1 block).
    EXPECT_GT(m["c2m"]["within"][0]["share"].get<double>(), 0.95) << m["c2m"].dump();
  }
  const auto cube = metrics(d + "/results/t/runs/cube/cube/rep-0");
  EXPECT_EQ(cube["extra"]["model_tracked"], 218);
  EXPECT_TRUE(cube["eval"].is_null());                                                           // no ground truth in mbt/cube
  EXPECT_EQ(metrics(d + "/results/t/runs/cube/cube-wrl/rep-0")["extra"]["model_tracked"], 218);  // the VRML model works too
}

TEST(TrackerPipeline, BadInputIsAClearError) {
  const std::string d = scratchDir("tracker-bad");
  writeText(d, "three.init", "3\n0 0 0\n1 0 0\n0 1 0\n");
  writeText(d, "px.txt", "1 1\n2 2\n3 3\n");
  const std::string base = "name: t\noutput: " + d + "/results\ndatasets:\n  - {name: corridor, type: synthetic, path: " + d +
                           "/data, synthetic: {frames: 4, width: 160, height: 120}}\npipelines:\n";
  auto configError = [&](const std::string& pipe) {
    const CliRun r = bench({"run", "--quiet", writeText(d, "c.yaml", base + pipe)}, d + "/log.txt");
    return r.output;
  };
  EXPECT_NE(configError("  - {name: x, type: tracker, params: {mode: model-and-vo}}\n").find("c.yaml:6: pipelines[0].params.mode"),
            std::string::npos);
  EXPECT_NE(configError("  - {name: x, type: tracker, params: {init: points}}\n").find("init_points"), std::string::npos);
  // A rule across options names the option in the user's words, with its line.
  EXPECT_NE(
      configError("  - {name: x, type: tracker, params: {near: 2, far: 1}}\n").find("c.yaml:6: pipelines[0].params.far: far must be beyond near"),
      std::string::npos)
      << configError("  - {name: x, type: tracker, params: {near: 2, far: 1}}\n");
  // The structs check themselves by their tables: the key is the option's (max_projection_error,
  // not the field's max_projection_error_deg).
  LossThresholds loss;
  loss.max_projection_error_deg = 95;
  const auto [key, message] = optionError(loss);
  EXPECT_EQ(key, "max_projection_error");
  EXPECT_NE(message.find("max_projection_error must be"), std::string::npos) << message;
  // A model with an unknown keyword: the run fails naming the file and line, before ViSP sees it.
  writeText(d, "bad.cao", "V1\n# points\n3\n0 0 0\n1 0 0\n0 1 0\ncylinders 2\n");
  {
    const CliRun r = bench(
        {"run", "--quiet", writeText(d, "c.yaml", base + "  - {name: x, type: tracker, params: {mode: model-only, model: " + d + "/bad.cao}}\n")},
        d + "/log.txt");
    EXPECT_EQ(r.code, 1) << r.output;
    const auto m = metrics(d + "/results/t/runs/corridor/x/rep-0");
    EXPECT_NE(m["error"].get<std::string>().find("bad.cao:"), std::string::npos) << m.dump();
  }
  // A run whose init file has too few points fails with the file named; the matrix goes on.
  const CliRun r = bench(
      {"run", "--quiet",
       writeText(d, "c.yaml",
                 base + "  - {name: x, type: tracker, params: {init: points, init_points: " + d + "/three.init, init_pixels: " + d + "/px.txt}}\n")},
      d + "/log.txt");
  EXPECT_EQ(r.code, 1) << r.output;
  const auto m = metrics(d + "/results/t/runs/corridor/x/rep-0");
  EXPECT_NE(m["error"].get<std::string>().find("three.init:1: 3 points: the initial pose needs at least 4"), std::string::npos) << m.dump();
}

}  // namespace
}  // namespace bench
