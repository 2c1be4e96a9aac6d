// The RGB-D variant: depth lifting, motion on synthetic RGB-D pairs with known motion, the pose
// graph on a perturbed loop, the keyframe bundle adjustment with depth residuals, the pipeline on
// the synthetic corridor (ATE, fused cloud on the mesh, noisy depth), the external reset, and
// frames without depth.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <tuple>

#include "datasets/images.h"
#include "datasets/loaders/registry.h"
#include "datasets/synthetic/corridor_scene.h"
#include "datasets/synthetic/generator.h"
#include "datasets/synthetic/renderer.h"
#include "pipelines/registry.h"
#include "src/core/evaluate.h"
#include "src/io/ply.h"
#include "src/rgbd/depth_registration.h"
#include "src/rgbd/keyframe_ba.h"
#include "src/rgbd/rgbd_odometry.h"
#include "tests/option_errors.h"
#include "tests/test_data.h"
#include "tests/test_matches.h"
#include "tests/test_paths.h"

namespace bench {
namespace {

const Dataset& corridor() {
  static const Dataset d = [] {
    SyntheticOptions o;
    o.frames = 40;
    return generatedCorridor("rgbd-corridor", o);
  }();
  return d;
}

Intrinsics kOf(const Dataset& d) { return d.K; }

// The odometry's structs check themselves by their tables (src/rgbd/rgbd_options.cc): a value out
// of a row's range and a rule across options both name the option, in the user's words.
TEST(RgbdOptions, ChecksNameTheOption) {
  auto error = [](const nlohmann::json& params) {
    try {
      createPipeline("rgbd", Params(params, "pipelines[0].params"));
    } catch (const std::exception& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(error({{"min_depth", 3.0}, {"max_depth", 2.0}}).find("pipelines[0].params.max_depth: rgbd: max_depth must be beyond min_depth"),
            std::string::npos)
      << error({{"min_depth", 3.0}, {"max_depth", 2.0}});
  EXPECT_NE(
      error({{"depth_offset_resolution", 0.2}}).find("pipelines[0].params.depth_offset_resolution: rgbd: depth_offset_resolution must be at most"),
      std::string::npos)
      << error({{"depth_offset_resolution", 0.2}});
  EXPECT_EQ(error({{"min_depth", 0.5}, {"max_depth", 4.0}, {"depth_offset_resolution", 0.01}}), "");
  // The map's depth range comes from other options: the error names the one to change.
  EXPECT_NE(error({{"min_depth", 7.0}}).find("pipelines[0].params.min_depth: the map's depth range is empty"), std::string::npos)
      << error({{"min_depth", 7.0}});
  EXPECT_NE(error({{"map_max_depth", 0.1}}).find("pipelines[0].params.map_max_depth: the map's depth range is empty"), std::string::npos)
      << error({{"map_max_depth", 0.1}});
  KeyframeBaOptions ba;
  ba.iterations = 0;
  EXPECT_EQ(optionError(ba).first, "ba_iterations") << optionError(ba).second;
}

TEST(DepthLift, NearestValidBilinearAndRange) {
  cv::Mat d(4, 4, CV_32F, cv::Scalar(0));
  d.at<float>(1, 1) = 2.0f;
  d.at<float>(1, 2) = 2.0f;
  d.at<float>(2, 1) = 2.0f;
  d.at<float>(2, 2) = 2.2f;
  DepthLiftOptions o;
  EXPECT_DOUBLE_EQ(depthAt(d, 1.2, 1.1, o), 2.0);   // nearest reading
  EXPECT_DOUBLE_EQ(depthAt(d, 0.0, 0.0, o), 2.0);   // a valid neighbour within 3x3
  EXPECT_NEAR(depthAt(d, 3.0, 3.0, o), 2.2, 1e-6);  // float depth
  d.at<float>(2, 2) = 2.05f;
  o.bilinear = true;
  EXPECT_NEAR(depthAt(d, 1.5, 1.5, o), (2.0 * 3 + 2.05) / 4, 1e-6);
  o.max_depth = 1.5;
  EXPECT_DOUBLE_EQ(depthAt(d, 1.5, 1.5, o), 0.0);  // out of range: no reading
  const Intrinsics K{500, 500, 320, 240};
  const Vec3 p = backProject(K, 420, 240, 2.0);
  EXPECT_NEAR(p.x(), 0.4, 1e-12);
  EXPECT_NEAR(p.z(), 2.0, 1e-12);
}

// The depth the pipelines get (the dataset's files through its loader and depth scale) is the
// scene's: against the renderer's metric z-depth of the same pose, pixel for pixel.
TEST(DepthLift, DatasetDepthScaleOnSynthetic) {
  const Dataset& d = corridor();
  const CorridorScene scene = makeCorridor(SyntheticOptions().seed);
  for (std::size_t i : {std::size_t{0}, std::size_t{25}}) {
    const cv::Mat depth = loadDepth(d, i);
    ASSERT_TRUE(d.frames[i].gt.has_value());
    const RenderedView truth = renderView(scene, d.K, *d.frames[i].gt);
    ASSERT_EQ(depth.size(), truth.depth.size());
    std::vector<double> diff;
    for (int y = 0; y < depth.rows; y += 4)
      for (int x = 0; x < depth.cols; x += 4)
        if (truth.depth.at<float>(y, x) > 0 && depth.at<float>(y, x) > 0)
          diff.push_back(std::abs(depth.at<float>(y, x) - truth.depth.at<float>(y, x)));
    ASSERT_GT(diff.size(), 1000u);
    std::sort(diff.begin(), diff.end());
    EXPECT_LT(diff[diff.size() / 2], 5e-4) << "frame " << i << ": median |depth - scene| (the files keep 0.2 mm)";
    EXPECT_LT(diff[diff.size() * 99 / 100], 2e-3) << "frame " << i;
    double mn, mx;
    cv::minMaxLoc(truth.depth, &mn, &mx);
    EXPECT_GT(mx, 3.0) << "the view goes down the corridor: the comparison spans metres";
  }
}

// Depth not registered to colour: the synthetic corridor rendered with its depth camera 2.5 cm to
// the right (synthetic.depth_offset_x) holds that camera's depth, not the colour camera's; moved
// into the colour camera's pixels (registerDepth) it is the colour camera's depth again.
TEST(DepthRegistration, UnregisteredSyntheticDepthRegisteredBack) {
  SyntheticOptions so;
  so.frames = 3;
  so.depth_offset_x = 0.025;
  const Dataset d = generatedCorridor("rgbd-corridor-offset", so);
  const CorridorScene scene = makeCorridor(so.seed);
  const RenderedView colour_view = renderView(scene, d.K, *d.frames[1].gt);
  Pose cam_from_depth = Pose::Identity();
  cam_from_depth(0, 3) = 0.025;
  const RenderedView depth_view = renderView(scene, d.K, *d.frames[1].gt * cam_from_depth);
  const cv::Mat raw = loadDepth(d, 1);
  DepthRegistration r;
  r.offset = Vec3(0.025, 0, 0);
  const cv::Mat registered = registerDepth(raw, d.K, r);
  // The share of pixels within 2 mm of a camera's true depth, and the median difference.
  auto agreement = [](const cv::Mat& a, const cv::Mat& truth) {
    std::vector<double> diff;
    int near = 0;
    for (int y = 0; y < a.rows; y += 2)
      for (int x = 0; x < a.cols; x += 2)
        if (a.at<float>(y, x) > 0 && truth.at<float>(y, x) > 0) {
          diff.push_back(std::abs(a.at<float>(y, x) - truth.at<float>(y, x)));
          near += diff.back() < 2e-3 ? 1 : 0;
        }
    std::sort(diff.begin(), diff.end());
    return std::make_pair(static_cast<double>(near) / static_cast<double>(diff.size()), diff[diff.size() / 2]);
  };
  EXPECT_GT(agreement(raw, depth_view.depth).first, 0.99) << "the files hold the depth camera's view";
  const auto [raw_share, raw_median] = agreement(raw, colour_view.depth);
  const auto [reg_share, reg_median] = agreement(registered, colour_view.depth);
  EXPECT_LT(raw_share, 0.8) << "unregistered depth is not the colour camera's (the corridor's walls are slanted)";
  EXPECT_GT(reg_share, 0.97) << "registered: the colour camera's depth";
  EXPECT_LT(reg_median, 5e-4);
  EXPECT_GT(raw_median, 2 * reg_median);
  int holes = 0, valid = 0;
  for (int y = 0; y < registered.rows; ++y)
    for (int x = 40; x < registered.cols; ++x) {  // the left border is what the depth camera does not see
      valid += colour_view.depth.at<float>(y, x) > 0 ? 1 : 0;
      holes += colour_view.depth.at<float>(y, x) > 0 && !(registered.at<float>(y, x) > 0) ? 1 : 0;
    }
  EXPECT_LT(holes, valid / 50) << "readings land on (nearly) every pixel";
  // The identity is a copy; a linear error of the readings is taken out; nonsense is refused.
  const cv::Mat same = registerDepth(raw, d.K, DepthRegistration());
  EXPECT_EQ(cv::norm(same, raw, cv::NORM_INF), 0.0);
  DepthRegistration lin;
  lin.scale = 0.5;
  lin.shift = 0.1;
  const cv::Mat scaled = registerDepth(raw, d.K, lin);
  EXPECT_NEAR(scaled.at<float>(240, 320), 0.5 * raw.at<float>(240, 320) + 0.1, 1e-6);
  DepthRegistration bad;
  bad.scale = 0;
  EXPECT_THROW(bad.validate(), std::invalid_argument);
  bad = DepthRegistration();
  bad.offset = Vec3(2, 0, 0);
  EXPECT_THROW(bad.validate(), std::invalid_argument);
  cv::Mat u16(4, 4, CV_16U, cv::Scalar(1));
  EXPECT_THROW(registerDepth(u16, d.K, r), std::invalid_argument);
}

TEST(RgbdMotion, RecoversKnownMotionOnSyntheticPair) {
  const Dataset& d = corridor();
  const Intrinsics K = kOf(d);
  RgbdOdometryOptions o;
  auto frame = [&](std::size_t i) {
    cv::Mat g = loadGray(d, i);
    return makeRgbdFrame(g, loadDepth(d, i), K, o.surf, o.lift);
  };
  const RgbdFrame a = frame(0), b = frame(4);
  FeatureIndex ia(a.features, o.motion.match), ib(b.features, o.motion.match);
  const MotionResult m = estimateMotion(a, ia, b, ib, K, o.motion, 1);
  ASSERT_TRUE(m.ok) << m.failure;
  const Pose truth = relativePose(*d.frames[4].gt, *d.frames[0].gt);  // camera 0 points into camera 4
  EXPECT_LT((m.T_cur_ref.block<3, 1>(0, 3) - truth.block<3, 1>(0, 3)).norm(), 0.005);
  EXPECT_LT(rotationAngle(m.T_cur_ref.block<3, 3>(0, 0).transpose() * truth.block<3, 3>(0, 0)) * 180 / M_PI, 0.2);
  EXPECT_GT(m.inliers, 100);
}

// The motion's depth alignment (depth_alignment.h) on the same pair: from the keypoints' pose,
// and from the true one moved by 1 cm and 0.5 deg with no keypoint at all, the depth of both
// frames brings the motion closer to the truth.
TEST(DepthAlignment, BothFramesDepthBringsTheMotionCloser) {
  const Dataset& d = corridor();
  const Intrinsics K = kOf(d);
  RgbdOdometryOptions o;
  auto frame = [&](std::size_t i) {
    const cv::Mat depth = loadDepth(d, i);
    RgbdFrame f = makeRgbdFrame(loadGray(d, i), depth, K, o.surf, o.lift);
    f.surface = makeDepthSurface(depth, K, o.lift.min_depth, o.lift.max_depth, o.motion.align);
    return f;
  };
  const RgbdFrame a = frame(0), b = frame(4);
  ASSERT_FALSE(a.surface.empty());
  EXPECT_GT(a.surface.samples.size(), 5000u);
  const Pose truth = relativePose(*d.frames[4].gt, *d.frames[0].gt);
  auto errors = [&](const Pose& T) {
    return std::make_pair((T.block<3, 1>(0, 3) - truth.block<3, 1>(0, 3)).norm(),
                          rotationAngle(T.block<3, 3>(0, 0).transpose() * truth.block<3, 3>(0, 0)) * 180 / M_PI);
  };
  FeatureIndex ia(a.features, o.motion.match), ib(b.features, o.motion.match);
  MotionOptions plain = o.motion;
  plain.align.enabled = false;
  const MotionResult p = estimateMotion(a, ia, b, ib, K, plain, 1), m = estimateMotion(a, ia, b, ib, K, o.motion, 1);
  ASSERT_TRUE(p.ok && m.ok);
  EXPECT_FALSE(p.depth_aligned);
  EXPECT_TRUE(m.depth_aligned);
  RgbdFrame bare = b;  // the current frame without its surface: refused, the keypoints' pose stands
  bare.surface = DepthSurface();
  const MotionResult refused = estimateMotion(a, ia, bare, ib, K, o.motion, 1);
  ASSERT_TRUE(refused.ok);
  EXPECT_FALSE(refused.depth_aligned);
  EXPECT_TRUE(refused.T_cur_ref.isApprox(p.T_cur_ref, 1e-12));
  const auto [pt, pr] = errors(p.T_cur_ref);
  const auto [mt, mr] = errors(m.T_cur_ref);
  std::printf("keypoints: %.3f mm %.4f deg; with depth: %.3f mm %.4f deg\n", 1000 * pt, pr, 1000 * mt, mr);
  EXPECT_LT(mt, 0.5 * pt);
  EXPECT_LT(mr, pr);
  Pose start = truth;
  start.block<3, 3>(0, 0) = Eigen::AngleAxisd(0.5 * M_PI / 180, Vec3(0, 1, 0)).toRotationMatrix() * truth.block<3, 3>(0, 0);
  start.block<3, 1>(0, 3) += Vec3(0.01, 0, 0);
  const DepthAlignResult r = alignWithDepth(a.surface, b.surface, K, start, {}, {}, o.motion.align);
  ASSERT_TRUE(r.ok);
  const auto [rt, rr] = errors(r.T_cur_ref);
  std::printf("from 10 mm, 0.5 deg off, depth alone: %.3f mm %.4f deg (%d associations, %d steps)\n", 1000 * rt, rr, r.associations, r.iterations);
  EXPECT_LT(rt, 0.002);
  EXPECT_LT(rr, 0.1);
  // Off, or without depth, the frame has no surface and the motion is the keypoints'.
  MotionOptions off = o.motion;
  off.align.enabled = false;
  EXPECT_TRUE(makeDepthSurface(loadDepth(d, 0), K, o.lift.min_depth, o.lift.max_depth, off.align).empty());
  // Tracked, a frame keeps only what a reference needs: its samples, not the grids (1.8 MB a VGA
  // frame; a keyframe is kept to the end of the run).
  RgbdOdometry odo(K, o, 1);
  const std::shared_ptr<PreparedFrame> f = odo.prepare(loadGray(d, 0), loadDepth(d, 0));
  ASSERT_GT(f->data.surface.points.capacity(), 0u);
  odo.track(0, f);
  EXPECT_EQ(f->data.surface.points.capacity(), 0u);
  EXPECT_EQ(f->data.surface.normals.capacity(), 0u);
  EXPECT_EQ(f->data.surface.samples.size(), a.surface.samples.size());
}

TEST(PoseGraph, RecoversAPerturbedLoop) {
  // A square loop of 40 poses; odometry edges with a small bias, and a loop closure edge.
  std::vector<Pose> truth;
  for (int i = 0; i < 40; ++i) {
    const double a = 2 * M_PI * i / 40;
    truth.push_back(makePose(Eigen::AngleAxisd(a, Vec3::UnitZ()).toRotationMatrix(), Vec3(3 * std::cos(a), 3 * std::sin(a), 0)));
  }
  std::vector<PoseEdge> edges;
  const Pose bias = makePose(Eigen::AngleAxisd(0.01, Vec3::UnitZ()).toRotationMatrix(), Vec3(0.02, 0, 0));
  for (int i = 0; i + 1 < 40; ++i)
    edges.push_back({i, i + 1, relativePose(truth[static_cast<std::size_t>(i)], truth[static_cast<std::size_t>(i + 1)]) * bias, 100});
  edges.push_back({0, 39, relativePose(truth[0], truth[39]), 100});
  std::vector<Pose> poses(40);
  poses[0] = truth[0];
  for (int i = 1; i < 40; ++i)
    poses[static_cast<std::size_t>(i)] = poses[static_cast<std::size_t>(i - 1)] * edges[static_cast<std::size_t>(i - 1)].T_from_to;
  const double drift = (poses[39].block<3, 1>(0, 3) - truth[39].block<3, 1>(0, 3)).norm();
  optimisePoseGraph(poses, edges, {0}, PoseGraphOptions());
  const double after = (poses[39].block<3, 1>(0, 3) - truth[39].block<3, 1>(0, 3)).norm();
  EXPECT_GT(drift, 0.5);
  EXPECT_LT(after, 0.1 * drift);
  double worst = 0;
  for (int i = 0; i < 40; ++i)
    worst = std::max(worst, (poses[static_cast<std::size_t>(i)].block<3, 1>(0, 3) - truth[static_cast<std::size_t>(i)].block<3, 1>(0, 3)).norm());
  EXPECT_LT(worst, 0.4);
}

// loop_k and random_loops reach the odometry: the number of loop-closure attempts follows from the
// keyframes (the previous K of each new keyframe, less the one the odometry just used, and R random
// earlier ones once there are more than K), the edges found are a share of them, and they move the
// trajectory the pose graph returns.
// Four keyframes round a cloud of landmarks, keypoints with 0.3 px of noise and depth with the
// noise model's (3 mm at 1 m, quadratic): the adjustment brings keyframes perturbed by centimetres
// back to within millimetres, with the first one held. A wrong match (joining two landmarks), a
// component with two features of one keyframe and a depth reading off an edge are left out and
// counted, and do not pull the answer.
TEST(KeyframeBa, DepthAndReprojectionRecoverPerturbedKeyframes) {
  std::mt19937 rng(3);
  std::normal_distribution<double> N(0, 1);
  std::uniform_real_distribution<double> U(-1, 1);
  const Intrinsics K{525, 525, 320, 240, 640, 480};
  std::vector<Pose> truth;
  for (int k = 0; k < 4; ++k) {
    const double a = 0.12 * k;  // turning round the cloud, 0.3 m apart
    truth.push_back(makePose(Eigen::AngleAxisd(a, Vec3::UnitY()).toRotationMatrix(), Vec3(0.3 * k, 0.02 * k, 0.05 * k)));
  }
  std::vector<Vec3> landmarks;
  for (int i = 0; i < 300; ++i) landmarks.emplace_back(0.6 + 1.2 * U(rng), 0.8 * U(rng), 3.0 + U(rng));
  const KeyframeBaOptions o;
  std::vector<RgbdFrame> frames(4);
  for (int k = 0; k < 4; ++k) {
    const Pose c = inverseRigid(truth[static_cast<std::size_t>(k)]);
    for (const Vec3& X : landmarks) {
      const Vec3 p = c.block<3, 3>(0, 0) * X + c.block<3, 1>(0, 3);
      SurfKeypoint kp;
      kp.x = static_cast<float>(K.fx * p.x() / p.z() + K.cx + 0.3 * N(rng));
      kp.y = static_cast<float>(K.fy * p.y() / p.z() + K.cy + 0.3 * N(rng));
      frames[static_cast<std::size_t>(k)].features.keypoints.push_back(kp);
      const double z = p.z() + o.depth_sigma * p.z() * p.z() * N(rng);
      frames[static_cast<std::size_t>(k)].points.push_back(backProject(K, kp.x, kp.y, z));
    }
  }
  frames[2].points[7].z() += 0.5;  // a reading off a depth edge
  std::vector<VerifiedPair> links = everyPairMatched(4, 300);
  frames[3].features.keypoints[10].x += 40;  // a wrong match: keyframe 3's feature of landmark 10 is elsewhere
  links[1].matches.emplace_back(20, 21);     // landmark 20 of keyframe 0 with 21 of keyframe 2, which also holds 20
  std::vector<Pose> poses = truth;
  for (std::size_t k = 1; k < 4; ++k)
    poses[k] = poses[k] * makePose(Eigen::AngleAxisd(0.01, Vec3(N(rng), N(rng), N(rng)).normalized()).toRotationMatrix(), Vec3(0.02, -0.015, 0.01));
  auto error = [&](const std::vector<Pose>& p) {
    double e = 0;
    for (std::size_t k = 0; k < 4; ++k) e = std::max(e, (p[k].block<3, 1>(0, 3) - truth[k].block<3, 1>(0, 3)).norm());
    return e;
  };
  ASSERT_GT(error(poses), 0.02);
  const KeyframeBaReport r = adjustKeyframes(poses, {&frames[0], &frames[1], &frames[2], &frames[3]}, links, {1, 0, 0, 0}, K, o);
  EXPECT_LT(error(poses), 2e-3) << "metres, largest keyframe centre error";
  EXPECT_EQ(r.ambiguous, 1) << "the component of 20 and 21 holds two features of keyframe 2";
  EXPECT_EQ(r.landmarks, 298) << "300, less 20 + 21";
  EXPECT_EQ(r.rejected, 1) << "the wrong match";
  EXPECT_GE(r.rejected_depth, 1) << "the reading off the edge";
  EXPECT_GT(r.depth_observations, 1100);
  EXPECT_LT(r.final_rmse_px, 0.6);
  EXPECT_GT(r.initial_rmse_px, 2.0);
  // Without a held keyframe there is no gauge: nothing is adjusted.
  std::vector<Pose> free = truth;
  EXPECT_EQ(adjustKeyframes(free, {&frames[0], &frames[1], &frames[2], &frames[3]}, links, {0, 0, 0, 0}, K, o).observations, 0);
}

TEST(RgbdPipeline, LoopClosureOptionsAddTheirEdges) {
  const Dataset& d = corridor();
  auto run = [&](int k, int r, const std::string& name) {
    auto p = createPipeline("rgbd", Params(nlohmann::json{{"loop_k", k}, {"random_loops", r}}, "params"));
    RunContext ctx;
    ctx.work_dir = scratchDir("rgbd-loops-" + name);
    PipelineOutput out;
    p->run(d, ctx, out);
    return out;
  };
  const PipelineOutput none = run(0, 0, "none"), prev = run(3, 0, "prev"), rnd = run(3, 2, "random");
  EXPECT_EQ(none.extra["loop_attempts"], 0);
  EXPECT_EQ(none.extra["loop_edges"], 0);
  auto bounds = [](const PipelineOutput& o, int k, int r) {
    const int K = o.extra["keyframes"];
    int most = 0;
    for (int n = 0; n < K; ++n) most += std::min(n, k) + (n > k ? r : 0);
    return std::pair<int, int>(most - K, most);
  };
  for (const auto& [o, k, r] : {std::tuple<const PipelineOutput&, int, int>{prev, 3, 0}, {rnd, 3, 2}}) {
    const int attempts = o.extra["loop_attempts"], edges = o.extra["loop_edges"];
    const auto [lo, hi] = bounds(o, k, r);
    EXPECT_GE(attempts, lo) << "k " << k << " r " << r;
    EXPECT_LE(attempts, hi) << "k " << k << " r " << r;
    EXPECT_GT(edges, attempts / 4) << "most loops on this walk close";
    EXPECT_LE(edges, attempts);
    EXPECT_GE(o.extra["keyframes"].get<int>(), 5);
  }
  EXPECT_GT(rnd.extra["loop_attempts"].get<int>(), prev.extra["loop_attempts"].get<int>());
  // The edges change the answer: the trajectories differ (and stay accurate).
  double moved = 0;
  for (std::size_t i = 0; i < none.trajectory.size(); ++i)
    moved = std::max(moved, (none.trajectory.position(i) - prev.trajectory.position(i)).norm());
  EXPECT_GT(moved, 1e-5);
  for (const PipelineOutput* o : {&none, &prev, &rnd}) EXPECT_LT(evaluate(d.groundTruth(), o->trajectory, EvalOptions()).ape_translation.rmse, 0.01);
}

TEST(RgbdPipeline, SyntheticCorridorAccurateWithCloudOnTheMesh) {
  const Dataset& d = corridor();
  auto p = createPipeline("rgbd", Params(nlohmann::json::object(), "params"));
  RunContext ctx;
  ctx.work_dir = scratchDir("rgbd-run");
  PipelineOutput out;
  p->run(d, ctx, out);
  ASSERT_EQ(out.trajectory.size(), 40u);
  const EvalResult r = evaluate(d.groundTruth(), out.trajectory, EvalOptions());
  EXPECT_LT(r.ape_translation.rmse, 0.01) << r.ape_translation.rmse;  // 1.8 m walk
  EXPECT_NEAR(r.alignment.s, 1.0, 0.01);                              // depth gives metric scale
  ASSERT_TRUE(out.cloud.has_value());
  ASSERT_GT(out.cloud->size(), 5000u);
  // The map is in the first camera's frame: bring it to the world with the first ground-truth pose.
  const TriangleMesh mesh = readPlyMesh(d.reference_mesh);
  std::vector<std::pair<Vec3, double>> planes;
  for (const auto& t : mesh.triangles) {
    const Vec3 n = (mesh.vertices[t[1]] - mesh.vertices[t[0]]).cross(mesh.vertices[t[2]] - mesh.vertices[t[0]]).normalized();
    planes.emplace_back(n, n.dot(mesh.vertices[t[0]]));
  }
  const Pose T0 = *d.frames[0].gt;
  double sum = 0;
  int n = 0;
  for (std::size_t i = 0; i < out.cloud->size(); i += 50) {
    const Vec3 pw = T0.block<3, 3>(0, 0) * out.cloud->points[i].cast<double>() + T0.block<3, 1>(0, 3);
    double best = 1e9;
    for (const auto& [nn, off] : planes) best = std::min(best, std::abs(nn.dot(pw) - off));
    sum += best;
    ++n;
  }
  EXPECT_LT(sum / n, 0.01) << "mean distance of the fused cloud to the mesh planes";
  EXPECT_GE(out.extra["keyframes"].get<int>(), 3);
  // The motions it used, and how many the depth alignment refined: most (on this walk some loop
  // closures see too little common surface: 368 of 389); without the alignment none.
  const int motions = out.extra["motions"], aligned = out.extra["depth_aligned_motions"];
  EXPECT_EQ(motions, 39 + out.extra["loop_edges"].get<int>()) << "one a frame after the first (none lost), and the loop edges";
  EXPECT_GE(aligned, 0.9 * motions);
  EXPECT_LE(aligned, motions);
  PipelineOutput plain;
  createPipeline("rgbd", Params(nlohmann::json{{"depth_align", false}}, "params"))->run(d, ctx, plain);
  EXPECT_EQ(plain.extra["depth_aligned_motions"].get<int>(), 0);
  EXPECT_GE(plain.extra["motions"].get<int>(), 39);
}

// The rgbd pipeline with `params` on `d` (its work folder `scratch`): every frame has a pose; the
// ATE after Sim(3) and the output.
std::pair<double, PipelineOutput> runRgbd(const Dataset& d, const nlohmann::json& params, const std::string& scratch) {
  auto p = createPipeline("rgbd", Params(params, "params"));
  RunContext ctx;
  ctx.work_dir = scratchDir(scratch);
  PipelineOutput out;
  p->run(d, ctx, out);
  EXPECT_EQ(out.trajectory.size(), d.frames.size()) << scratch;
  const double ate = evaluate(d.groundTruth(), out.trajectory, EvalOptions()).ape_translation.rmse;
  return {ate, std::move(out)};
}

// The corridor of 40 frames with depth noise of `noise` m at 1 m (quadratic in depth).
Dataset noisyDepthCorridor(const std::string& scratch, double noise) {
  SyntheticOptions so;
  so.frames = 40;
  so.depth_noise = noise;
  return generatedCorridor(scratch, so);
}

// Depth as a measurement with its noise model: on the corridor with noisy depth (5 mm at 1 m,
// quadratic), the keyframe bundle adjustment (reprojection + weighted depth residuals) brings the
// trajectory well below the pose graph's alone; its counts say what it adjusted.
TEST(RgbdPipeline, KeyframeBundleAdjustmentMakesNoisyDepthHelp) {
  const Dataset d = noisyDepthCorridor("rgbd-corridor-depth-noise", 0.005);
  const auto [e_on, on] = runRgbd(d, {{"keyframe_ba", true}, {"depth_sigma", 0.005}}, "rgbd-ba-on");
  const auto [e_off, off] = runRgbd(d, {{"keyframe_ba", false}, {"depth_sigma", 0.005}}, "rgbd-ba-off");
  EXPECT_LT(e_on, 0.7 * e_off) << "ATE with the adjustment " << e_on << " m, without " << e_off << " m";
  EXPECT_GT(on.extra["ba_landmarks"].get<int>(), 500);
  EXPECT_GT(on.extra["ba_depth_observations"].get<int>(), on.extra["ba_observations"].get<int>() / 2);
  EXPECT_LT(on.extra["ba_rmse_px"][1].get<double>(), on.extra["ba_rmse_px"][0].get<double>());
  EXPECT_EQ(off.extra["ba_observations"].get<int>(), 0);
}

// The noise model measured from the data: on the corridor with depth noise of 10 mm at 1 m, told
// 2 mm (and 1 px), the adjustment weighted by what it was told trusts depth five times too much;
// measuring both sigmas from its first pass's residuals it finds the depth noise (within 40 %: 0.7
// of the truth here, the first pass's Huber loss having fitted many readings too closely)
// and the keypoints' (well under a pixel on rendered images), reports them, and the trajectory is
// better for it. Without the measurement the reported sigmas are the given ones.
TEST(RgbdPipeline, KeyframeAdjustmentMeasuresItsNoiseModel) {
  const Dataset d = noisyDepthCorridor("rgbd-corridor-depth-noise10", 0.01);
  const auto [e_given, given] = runRgbd(d, {{"ba_estimate_noise", false}, {"depth_sigma", 0.002}}, "rgbd-noise-given");
  const auto [e_est, est] = runRgbd(d, {{"ba_estimate_noise", true}, {"depth_sigma", 0.002}}, "rgbd-noise-estimated");
  EXPECT_DOUBLE_EQ(given.extra["ba_sigmas"][0].get<double>(), 1.0);
  EXPECT_DOUBLE_EQ(given.extra["ba_sigmas"][1].get<double>(), 0.002);
  const double px = est.extra["ba_sigmas"][0].get<double>(), dz = est.extra["ba_sigmas"][1].get<double>();
  EXPECT_GT(px, 0.1);
  EXPECT_LT(px, 0.8);
  EXPECT_GT(dz, 0.006) << "depth noise measured " << dz << " m at 1 m, the truth 0.01";
  EXPECT_LT(dz, 0.014) << "depth noise measured " << dz << " m at 1 m, the truth 0.01";
  EXPECT_LT(e_est, 0.8 * e_given) << "ATE with the noise measured " << e_est << " m, with the given one " << e_given << " m";
}

// Depth from a camera 2.5 cm beside the colour camera, not registered: read as if it were, it
// costs the trajectory several times its error; told the offset, the pipeline registers it; asked
// to estimate it, the pipeline finds it from the data (within 2 mm) and gets the accuracy of the
// known offset. The estimate, its passes and its residuals are reported.
TEST(RgbdPipeline, DepthCameraOffsetGivenOrEstimatedFromTheData) {
  SyntheticOptions so;
  so.frames = 60;
  so.depth_offset_x = 0.025;
  const Dataset d = generatedCorridor("rgbd-corridor-offset60", so);
  auto run = [&](const nlohmann::json& params) { return runRgbd(d, params, "rgbd-offset"); };
  const auto [e_raw, raw] = run(nlohmann::json::object());
  const auto [e_known, known] = run({{"depth_offset_x", 0.025}});
  const auto [e_est, est] = run({{"estimate_depth_offset", true}});
  EXPECT_LT(e_known, 0.4 * e_raw) << "ATE with the offset known " << e_known << " m, read as registered " << e_raw << " m";
  EXPECT_LT(e_est, 1.3 * e_known) << "ATE with the offset estimated " << e_est << " m, known " << e_known << " m";
  ASSERT_TRUE(est.extra.contains("depth_offset_m")) << est.extra.dump();
  EXPECT_NEAR(est.extra["depth_offset_m"][0].get<double>(), 0.025, 0.002) << est.extra.dump();
  EXPECT_NEAR(est.extra["depth_offset_m"][1].get<double>(), 0.0, 0.002);
  EXPECT_GE(est.extra["depth_offset_passes"].get<int>(), 2);
  EXPECT_LT(est.extra["depth_offset_rmse_sigmas"][1].get<double>(), est.extra["depth_offset_rmse_sigmas"][0].get<double>() + 1e-12);
  EXPECT_GT(est.extra["depth_offset_readings"].get<int>(), 1000);
  EXPECT_TRUE(
      std::any_of(est.notes.begin(), est.notes.end(), [](const std::string& n) { return n.find("depth offset estimated") != std::string::npos; }));
  EXPECT_EQ(known.extra["depth_offset_m"][0].get<double>(), 0.025);
  EXPECT_FALSE(raw.extra.contains("depth_offset_m"));
  EXPECT_THROW(createPipeline("rgbd", Params(nlohmann::json{{"depth_offset_resolution", 0.2}}, "params")), Error);
  EXPECT_THROW(createPipeline("rgbd", Params(nlohmann::json{{"estimate_depth_offset", true}, {"depth_sigma", 0.0}}, "params")), Error);
  // An estimate beyond the trust range is refused, not used: the run keeps the given registration and says so.
  const auto [e_refused, refused] = run({{"estimate_depth_offset", true}, {"depth_offset_range", 0.002}, {"depth_offset_resolution", 0.001}});
  EXPECT_EQ(refused.extra["depth_offset_m"][0].get<double>(), 0.0) << refused.extra.dump();
  EXPECT_EQ(refused.extra["depth_offset_passes"].get<int>(), 1);
  EXPECT_FALSE(refused.extra.contains("depth_offset_estimate_m"));
  EXPECT_TRUE(std::any_of(refused.notes.begin(), refused.notes.end(), [](const std::string& n) {
    return n.find("not estimated from pass 1") != std::string::npos && n.find("beyond depth_offset_range") != std::string::npos &&
           n.find("as given") != std::string::npos;
  })) << ::testing::PrintToString(refused.notes);
  EXPECT_NEAR(e_refused, e_raw, 1e-9) << "the same run as reading depth as registered";
}

TEST(RgbdOdometry, ExternalResetReanchorsTheMap) {
  const Dataset& d = corridor();
  const Intrinsics K = kOf(d);
  RgbdOdometry odo(K, RgbdOdometryOptions(), 1);
  for (std::size_t i = 0; i < 10; ++i) odo.track(d.frames[i].stamp, loadGray(d, i), loadDepth(d, i));
  odo.resetPose(*d.frames[9].gt);  // from now on, poses are in the dataset's world frame
  for (std::size_t i = 10; i < 14; ++i) odo.track(d.frames[i].stamp, loadGray(d, i), loadDepth(d, i));
  EXPECT_EQ(odo.stats().resets, 1);
  EXPECT_EQ(odo.frames()[9].status, FrameStatus::Anchored);
  EXPECT_LT((odo.frames()[13].world_from_cam.block<3, 1>(0, 3) - d.frames[13].gt->block<3, 1>(0, 3)).norm(), 0.01);
  odo.optimise();  // the anchor stays where it was put
  EXPECT_LT((odo.frames()[9].world_from_cam - *d.frames[9].gt).norm(), 1e-9);
}

TEST(RgbdOdometry, FramesWithoutDepthAreLostNotInvented) {
  const Dataset& d = corridor();
  RgbdOdometry odo(kOf(d), RgbdOdometryOptions(), 1);
  const cv::Mat zero(d.K.height, d.K.width, CV_32F, cv::Scalar(0));
  odo.track(d.frames[0].stamp, loadGray(d, 0), zero);  // no depth: cannot anchor
  EXPECT_EQ(odo.frames()[0].status, FrameStatus::Lost);
  odo.track(d.frames[1].stamp, loadGray(d, 1), loadDepth(d, 1));
  EXPECT_EQ(odo.frames()[1].status, FrameStatus::Tracked);
  // A frame with depth but a blank image: no features, lost and counted.
  odo.track(d.frames[2].stamp, cv::Mat(d.K.height, d.K.width, CV_8U, cv::Scalar(128)), loadDepth(d, 2));
  EXPECT_EQ(odo.frames()[2].status, FrameStatus::Lost);
  odo.track(d.frames[3].stamp, loadGray(d, 3), loadDepth(d, 3));
  EXPECT_EQ(odo.frames()[3].status, FrameStatus::Tracked);  // matched against frame 1 again
  EXPECT_EQ(odo.stats().lost, 2);
}

}  // namespace
}  // namespace bench
