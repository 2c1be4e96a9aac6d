// The SfM baseline's geometry (five-point + MSAC, triangulation, PnP, bundle adjustment) on
// synthetic scenes with known answers, and the whole pipeline on the synthetic corridor and on
// Strecha at reduced resolution.
#include <gtest/gtest.h>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <fstream>
#include <sstream>

#include <filesystem>
#include <opencv2/calib3d.hpp>
#include <random>
#include <set>

#include <sqlite3.h>

#include "datasets/images.h"
#include "datasets/loaders/registry.h"
#include "pipelines/colmap/colmap_database.h"
#include "datasets/synthetic/generator.h"
#include "pipelines/registry.h"
#include "src/core/evaluate.h"
#include "src/sfm/bundle_adjustment.h"
#include "src/sfm/incremental.h"
#include "src/sfm/two_view.h"
#include "src/io/colmap_model.h"
#include "src/util/subprocess.h"
#include "tests/test_cli.h"
#include "tests/test_data.h"
#include "tests/test_matches.h"
#include "tests/test_paths.h"

namespace bench {
namespace {

const Intrinsics kK{500, 500, 320, 240};

struct Scene {
  std::vector<Vec3> points;
  std::vector<CameraPose> cams;
};

Scene makeScene(int n_points, int n_cams, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> U(-1, 1);
  Scene s;
  for (int i = 0; i < n_points; ++i) s.points.emplace_back(U(rng) * 2, U(rng) * 1.5, 5 + U(rng) * 2);
  for (int c = 0; c < n_cams; ++c) {
    CameraPose p;
    p.R = Eigen::AngleAxisd(0.05 * c, Vec3(0.1, 1, 0.05).normalized()).toRotationMatrix();
    const Vec3 centre(0.4 * c, 0.05 * c, 0.02 * c);
    p.t = -p.R * centre;
    s.cams.push_back(p);
  }
  return s;
}

Eigen::Vector2d pix(const CameraPose& c, const Vec3& X) { return kK.project(c.toCamera(X)); }

// Runs the SfM pipeline with `params` on `data` (two threads), its work folder `work_dir`.
PipelineOutput runSfm(const Dataset& data, const nlohmann::json& params, const std::string& work_dir) {
  auto p = createPipeline("sfm", Params(params, "params"));
  RunContext ctx;
  ctx.work_dir = work_dir;
  ctx.threads = 2;
  PipelineOutput out;
  p->run(data, ctx, out);
  return out;
}

// Every stage in `names` is among the run's.
void expectStages(const PipelineOutput& out, const std::vector<std::string>& names) {
  std::vector<std::string> stages;
  for (const auto& st : out.stages) stages.push_back(st.first);
  for (const std::string& n : names) EXPECT_NE(std::find(stages.begin(), stages.end(), n), stages.end()) << n;
}

// The error creating an sfm pipeline with `params` gives, or "" when it is created.
// The courtyard scene with fewer, smaller views, generated once under `name` and loaded as TUM.
Dataset smallCourtyard(const std::string& name, int frames, int width, int height) {
  SyntheticOptions so;
  so.scene = "courtyard";
  so.frames = frames;
  so.width = width;
  so.height = height;
  return generatedCorridor(name, so);
}

std::string paramsError(const nlohmann::json& params) {
  try {
    createPipeline("sfm", Params(params, "pipelines[0].params"));
  } catch (const std::exception& e) {
    return e.what();
  }
  return "";
}

TEST(SfmGeometry, FivePointMsacRecoversPoseWithOutliers) {
  const Scene s = makeScene(300, 2, 1);
  std::mt19937 rng(2);
  std::normal_distribution<double> N(0, 0.3);
  std::uniform_real_distribution<double> U(0, 640);
  std::vector<cv::Point2f> a, b;
  for (std::size_t i = 0; i < s.points.size(); ++i) {
    Eigen::Vector2d p = pix(s.cams[0], s.points[i]), q = pix(s.cams[1], s.points[i]);
    if (i % 4 == 0) q = Eigen::Vector2d(U(rng), U(rng) * 0.75);  // 25 % outliers
    a.emplace_back(static_cast<float>(p.x() + N(rng)), static_cast<float>(p.y() + N(rng)));
    b.emplace_back(static_cast<float>(q.x() + N(rng)), static_cast<float>(q.y() + N(rng)));
  }
  const TwoViewResult r = verifyTwoView(a, b, kK, 1.0, 7, true);
  ASSERT_TRUE(r.ok);
  EXPECT_GT(r.inliers.size(), 170u);  // of 225 true inliers (noise 0.3 px, threshold 1 px)
  EXPECT_LE(r.inliers.size(), 225u);
  for (int i : r.inliers) EXPECT_NE(i % 4, 0) << "an outlier was kept";
  const CameraPose& truth = s.cams[1];  // relative to cams[0], which is the identity
  // The MSAC model before any refinement (bundle adjustment refines it in the pipeline).
  EXPECT_LT(rotationAngle(r.second_from_first.R.transpose() * truth.R), 1.0 * M_PI / 180);
  EXPECT_LT(std::acos(std::clamp(r.second_from_first.t.normalized().dot(truth.t.normalized()), -1.0, 1.0)), 3.0 * M_PI / 180);
}

TEST(SfmGeometry, TriangulationAndPnp) {
  const Scene s = makeScene(100, 4, 3);
  for (const Vec3& X : s.points) {
    std::vector<Eigen::Vector2d> px;
    for (const auto& c : s.cams) px.push_back(pix(c, X));
    Vec3 Y;
    ASSERT_TRUE(triangulateDlt(s.cams, px, kK, Y));
    EXPECT_LT((Y - X).norm(), 1e-8);
  }
  std::vector<Vec3> centres;
  for (const auto& c : s.cams) centres.push_back(c.centre());
  EXPECT_GT(triangulationAngle(centres, s.points[0]), 0.1);
  // PnP of the last camera from the 3D points.
  std::vector<cv::Point3d> obj;
  std::vector<cv::Point2d> img;
  for (const Vec3& X : s.points) {
    obj.emplace_back(X.x(), X.y(), X.z());
    const auto p = pix(s.cams[3], X);
    img.emplace_back(p.x(), p.y());
  }
  // The project's robust PnP (the one the incremental mapper registers images with), with a
  // quarter of the correspondences wrong by tens of pixels: every outlier rejected, the pose exact.
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> off(30.0, 80.0);
  std::vector<bool> outlier(img.size(), false);
  for (std::size_t i = 0; i < img.size(); i += 4) {
    img[i].x += off(rng);
    img[i].y -= off(rng);
    outlier[i] = true;
  }
  const PnpResult r = solvePnpRobust(obj, img, kK, 2.0, 200, 0.999, 30, 1);
  ASSERT_TRUE(r.ok);
  EXPECT_LT((r.cam_from_world.R - s.cams[3].R).norm(), 1e-6);
  EXPECT_LT((r.cam_from_world.t - s.cams[3].t).norm(), 1e-6);
  EXPECT_EQ(r.inliers.size(), 75u);
  for (int i : r.inliers) EXPECT_FALSE(outlier[static_cast<std::size_t>(i)]) << "outlier " << i << " kept";
  // Too few agreeing points for min_inliers: not ok, never a made-up pose.
  EXPECT_FALSE(solvePnpRobust(obj, img, kK, 2.0, 200, 0.999, 90, 1).ok);
}

TEST(SfmGeometry, BundleAdjustmentRecoversPerturbedScene) {
  Scene s = makeScene(200, 5, 4);
  std::vector<BaObservation> obs;
  for (int c = 0; c < 5; ++c)
    for (int p = 0; p < 200; ++p) obs.push_back({c, p, pix(s.cams[static_cast<std::size_t>(c)], s.points[static_cast<std::size_t>(p)])});
  std::mt19937 rng(5);
  std::normal_distribution<double> N(0, 1);
  std::vector<CameraPose> cams = s.cams;
  std::vector<Vec3> pts = s.points;
  for (std::size_t c = 2; c < cams.size(); ++c) {
    cams[c].R = Eigen::AngleAxisd(0.01, Vec3(N(rng), N(rng), N(rng)).normalized()).toRotationMatrix() * cams[c].R;
    cams[c].t += Vec3(N(rng), N(rng), N(rng)) * 0.02;
  }
  for (Vec3& X : pts) X += Vec3(N(rng), N(rng), N(rng)) * 0.05;
  Intrinsics K = kK;
  BaOptions o;
  o.fixed_cameras = {1, 1, 0, 0, 0};  // two fixed cameras fix the gauge, scale included
  const BaReport r = bundleAdjust(cams, pts, obs, K, o);
  EXPECT_GT(r.initial_rmse, 5.0);
  EXPECT_LT(r.final_rmse, 1e-3);
  for (std::size_t c = 0; c < cams.size(); ++c) EXPECT_LT((cams[c].centre() - s.cams[c].centre()).norm(), 1e-4);
  for (std::size_t p = 0; p < pts.size(); p += 17) EXPECT_LT((pts[p] - s.points[p]).norm(), 1e-3);
}

// The intrinsics adjusted with the scene (refine_intrinsics) come back from a wrong start; held, they
// stay exactly as given and the scene absorbs what it can (its error stays above the adjusted one's).
TEST(SfmGeometry, BundleAdjustmentRefinesOrHoldsTheIntrinsics) {
  const Scene s = makeScene(200, 5, 4);
  std::vector<BaObservation> obs;
  for (int c = 0; c < 5; ++c)
    for (int p = 0; p < 200; ++p) obs.push_back({c, p, pix(s.cams[static_cast<std::size_t>(c)], s.points[static_cast<std::size_t>(p)])});
  const Intrinsics wrong{kK.fx * 1.02, kK.fy * 0.985, kK.cx + 3.0, kK.cy - 2.0};
  BaOptions o;
  o.fixed_cameras = {1, 1, 0, 0, 0};
  for (const bool refine : {true, false}) {
    SCOPED_TRACE(refine ? "refined" : "held");
    std::vector<CameraPose> cams = s.cams;
    std::vector<Vec3> pts = s.points;
    Intrinsics K = wrong;
    o.refine_intrinsics = refine;
    const BaReport r = bundleAdjust(cams, pts, obs, K, o);
    EXPECT_GT(r.initial_rmse, 1.0);
    if (refine) {
      EXPECT_LT(r.final_rmse, 1e-3);
      EXPECT_NEAR(K.fx, kK.fx, 1e-3 * kK.fx);
      EXPECT_NEAR(K.fy, kK.fy, 1e-3 * kK.fy);
      EXPECT_NEAR(K.cx, kK.cx, 0.05);
      EXPECT_NEAR(K.cy, kK.cy, 0.05);
    } else {
      EXPECT_EQ(K.fx, wrong.fx);
      EXPECT_EQ(K.fy, wrong.fy);
      EXPECT_EQ(K.cx, wrong.cx);
      EXPECT_EQ(K.cy, wrong.cy);
      EXPECT_GT(r.final_rmse, 0.05);
    }
  }
}

// Four views of 300 points, every pair matched; pair (2, 3) also carries 40 wrong matches
// (point p in view 2 to point p + 1 in view 3, p even and < 80), each of which joins the tracks
// of p and p + 1 into one component with two features of views 2 and 3.
std::pair<std::vector<std::vector<Eigen::Vector2d>>, std::vector<VerifiedPair>> fourViewsWithWrongMatches() {
  const Scene s = makeScene(300, 4, 11);
  std::vector<std::vector<Eigen::Vector2d>> kps(4);
  std::mt19937 rng(12);
  std::normal_distribution<double> N(0, 0.2);
  for (int c = 0; c < 4; ++c)
    for (const Vec3& X : s.points)
      kps[static_cast<std::size_t>(c)].push_back(pix(s.cams[static_cast<std::size_t>(c)], X) + Eigen::Vector2d(N(rng), N(rng)));
  std::vector<VerifiedPair> pairs;
  for (int a = 0; a < 4; ++a)
    for (int b = a + 1; b < 4; ++b) {
      VerifiedPair vp{a, b, {}};
      for (int p = 0; p < 300; ++p) vp.matches.emplace_back(p, p);
      if (a == 2 && b == 3)
        for (int p = 0; p < 80; p += 2) vp.matches.emplace_back(p, p + 1);
      pairs.push_back(vp);
    }
  return {kps, pairs};
}

TEST(SfmGeometry, AmbiguousTracksAreDropped) {
  // Four views of 300 points, every pair matched; pair (2, 3) also carries 40 wrong matches
  // (point p in view 2 to point p + 1 in view 3, p even and < 80), each of which joins the tracks
  // of p and p + 1 into one component with two features of views 2 and 3. Those 40 components
  // are dropped whole; the other 220 tracks are reconstructed from all four views.
  const auto [kps, pairs] = fourViewsWithWrongMatches();
  IncrementalOptions o;
  o.min_angle_deg = 1.0;
  const Reconstruction r = reconstructIncremental(kps, pairs, kK, o);
  EXPECT_EQ(r.ambiguous_tracks, 40);
  ASSERT_EQ(std::count(r.registered.begin(), r.registered.end(), 1), 4);
  EXPECT_GE(r.points.size(), 215u);
  EXPECT_LE(r.points.size(), 220u);
  for (const auto& obs : r.point_obs) {
    EXPECT_EQ(obs.size(), 4u);
    for (const auto& [img, kp] : obs) EXPECT_GE(kp, 80) << "a point from an ambiguous component";
  }
}

TEST(SfmGeometry, TheMappersThresholdsAreItsOptions) {
  // The scene above, reconstructed as a whole by default; each moved threshold, set out of
  // reach, stops the mapper where it applies.
  const auto [kps, pairs] = fourViewsWithWrongMatches();
  IncrementalOptions o;
  o.min_angle_deg = 1.0;
  auto registered = [&](const IncrementalOptions& opt) {
    const Reconstruction r = reconstructIncremental(kps, pairs, kK, opt);
    return std::make_pair(std::count(r.registered.begin(), r.registered.end(), 1), r.failure[0]);
  };
  EXPECT_EQ(registered(o).first, 4);
  IncrementalOptions no_init = o;
  no_init.init.min_matches = 100000;
  EXPECT_EQ(registered(no_init).first, 0);
  EXPECT_NE(registered(no_init).second.find("no initial pair"), std::string::npos);
  IncrementalOptions few_points = o;
  few_points.init.min_points = 100000;
  EXPECT_EQ(registered(few_points).first, 0);
  // The failure says why: no candidate at all, or why the pair with the most matches was refused.
  EXPECT_NE(registered(no_init).second.find("no image pair has 100000 verified matches (init_min_matches)"), std::string::npos)
      << registered(no_init).second;
  EXPECT_NE(
      registered(few_points).second.find(" pairs tried, most matches first; 0 pairs skipped: a homography explains more than 70 % of their matches"),
      std::string::npos)
      << registered(few_points).second;
  EXPECT_NE(registered(few_points).second.find("points triangulated (fewer than 100000)"), std::string::npos) << registered(few_points).second;
  IncrementalOptions no_next = o;
  no_next.next_min_correspondences = 100000;
  // Every pair's model holds the pair alone, and each is dropped for the next (at most 10; the
  // four views have 6 pairs): none is left, and the failure says so.
  EXPECT_EQ(registered(no_next).first, 0);
  EXPECT_NE(registered(no_next).second.find("after 6 initial pairs whose model registered no third image"), std::string::npos)
      << registered(no_next).second;
  IncrementalOptions bad = o;
  bad.pnp_confidence = 0;
  EXPECT_THROW(reconstructIncremental(kps, pairs, kK, bad), std::invalid_argument);
}

TEST(SfmGeometry, AmbiguousTracksAreResolvedByGeometry) {
  // The scene of AmbiguousTracksAreDropped with resolve_ambiguous: each of the 40 components
  // holds two points (p and p + 1, four views each) joined by one wrong match; both are found,
  // every observation of a point is a feature of that point, and none is used twice.
  const auto [kps, pairs] = fourViewsWithWrongMatches();
  IncrementalOptions o;
  o.min_angle_deg = 1.0;
  o.resolve_ambiguous = true;
  const Reconstruction r = reconstructIncremental(kps, pairs, kK, o);
  EXPECT_EQ(r.ambiguous_tracks, 40);
  ASSERT_EQ(std::count(r.registered.begin(), r.registered.end(), 1), 4);
  EXPECT_GE(r.points.size(), 295u);
  EXPECT_LE(r.points.size(), 300u);
  EXPECT_GE(r.resolved_points, 76);
  std::set<std::pair<int, int>> seen;
  int from_components = 0;
  for (const auto& obs : r.point_obs) {
    EXPECT_EQ(obs.size(), 4u);
    std::set<int> imgs;
    for (const auto& [img, kp] : obs) {
      EXPECT_EQ(kp, obs.front().second) << "a point holds features of two scene points";
      EXPECT_TRUE(imgs.insert(img).second) << "two features of one image in a point";
      EXPECT_TRUE(seen.insert({img, kp}).second) << "a feature in two points";
    }
    from_components += obs.front().second < 80;
  }
  EXPECT_GE(from_components, 76);
}

TEST(SfmGeometry, TracksContinueByProjection) {
  // Four views of 300 points; view 3's features of points 0..99 were never matched (no pair holds
  // them), and beside each lies a decoy keypoint 1.5 px away with another descriptor. With
  // continue_tracks the 100 points find their feature in view 3 (and never the decoy); without
  // it they keep three observations.
  const Scene s = makeScene(300, 4, 11);
  std::mt19937 rng(13);
  std::normal_distribution<double> N(0, 0.2);
  std::vector<std::vector<Eigen::Vector2d>> kps(4);
  std::vector<cv::Mat> desc(4);
  cv::Mat point_desc(300, 64, CV_32F), decoy_desc(100, 64, CV_32F);
  cv::randn(point_desc, 0, 1);
  cv::randn(decoy_desc, 0, 1);
  for (int r = 0; r < 300; ++r) cv::normalize(point_desc.row(r), point_desc.row(r));
  for (int r = 0; r < 100; ++r) cv::normalize(decoy_desc.row(r), decoy_desc.row(r));
  for (int c = 0; c < 4; ++c) {
    for (const Vec3& X : s.points)
      kps[static_cast<std::size_t>(c)].push_back(pix(s.cams[static_cast<std::size_t>(c)], X) + Eigen::Vector2d(N(rng), N(rng)));
    desc[static_cast<std::size_t>(c)] = point_desc.clone();
  }
  for (int p = 0; p < 100; ++p) kps[3].push_back(kps[3][static_cast<std::size_t>(p)] + Eigen::Vector2d(1.5, 0));
  cv::vconcat(desc[3], decoy_desc, desc[3]);
  std::vector<VerifiedPair> pairs;
  for (int a = 0; a < 4; ++a)
    for (int b = a + 1; b < 4; ++b) {
      VerifiedPair vp{a, b, {}};
      for (int p = b == 3 ? 100 : 0; p < 300; ++p) vp.matches.emplace_back(p, p);
      pairs.push_back(vp);
    }
  IncrementalOptions o;
  o.min_angle_deg = 1.0;
  auto inView3 = [](const Reconstruction& r) {
    int n = 0;
    for (const auto& obs : r.point_obs)
      for (const auto& [img, kp] : obs)
        if (img == 3 && kp < 100) ++n;
    return n;
  };
  const Reconstruction plain = reconstructIncremental(kps, pairs, kK, o, {}, desc);
  ASSERT_EQ(std::count(plain.registered.begin(), plain.registered.end(), 1), 4);
  EXPECT_EQ(inView3(plain), 0);
  o.continue_tracks = true;
  const Reconstruction r = reconstructIncremental(kps, pairs, kK, o, {}, desc);
  ASSERT_EQ(std::count(r.registered.begin(), r.registered.end(), 1), 4);
  EXPECT_GE(inView3(r), 95);
  EXPECT_EQ(r.continued, inView3(r));
  for (const auto& obs : r.point_obs)
    for (const auto& [img, kp] : obs) {
      EXPECT_LT(kp, 300) << "a decoy became an observation";
      EXPECT_EQ(kp, obs.front().second) << "an observation of another point";
    }
}

// Six views of 600 points, every pair matched; half the keypoints found at scale 1.2 with 0.2 px
// of noise, half at scale 6 with 0.8 px. measure_scale_noise finds the two bands' noise in that
// ratio (4, within a third) and reports it; weighted by it, the cameras come out closer to the
// truth than with every observation weighted alike (measured: ratio 3.9, 0.4x the error).
TEST(SfmGeometry, ScaleBandNoiseIsMeasuredAndWeighs) {
  const Scene s = makeScene(600, 6, 21);
  std::mt19937 rng(22);
  std::normal_distribution<double> N(0, 1);
  std::vector<std::vector<Eigen::Vector2d>> kps(6);
  std::vector<std::vector<float>> scales(6);
  for (int c = 0; c < 6; ++c)
    for (std::size_t p = 0; p < s.points.size(); ++p) {
      const double noise = p % 2 ? 0.8 : 0.2;
      kps[static_cast<std::size_t>(c)].push_back(pix(s.cams[static_cast<std::size_t>(c)], s.points[p]) + noise * Eigen::Vector2d(N(rng), N(rng)));
      scales[static_cast<std::size_t>(c)].push_back(p % 2 ? 6.0f : 1.2f);
    }
  std::vector<VerifiedPair> pairs = everyPairMatched(6, 600);
  auto centreError = [&](const Reconstruction& r) {
    Eigen::Matrix3Xd est(3, 6), truth(3, 6);
    for (int c = 0; c < 6; ++c) {
      est.col(c) = r.cam_from_world[static_cast<std::size_t>(c)].centre();
      truth.col(c) = s.cams[static_cast<std::size_t>(c)].centre();
    }
    const Sim3 a = umeyamaAlignment(est, truth, true);
    double sum = 0;
    for (int c = 0; c < 6; ++c) sum += (a.apply(Vec3(est.col(c))) - Vec3(truth.col(c))).squaredNorm();
    return std::sqrt(sum / 6);
  };
  IncrementalOptions o;
  o.min_angle_deg = 1.0;
  o.global_ba_every = 2;
  const Reconstruction plain = reconstructIncremental(kps, pairs, kK, o, scales);
  ASSERT_EQ(std::count(plain.registered.begin(), plain.registered.end(), 1), 6);
  EXPECT_TRUE(plain.scale_band_sigma.empty());
  o.measure_scale_noise = true;
  const Reconstruction r = reconstructIncremental(kps, pairs, kK, o, scales);
  ASSERT_EQ(std::count(r.registered.begin(), r.registered.end(), 1), 6);
  ASSERT_EQ(r.scale_band_sigma.size(), 8u);
  const double small = r.scale_band_sigma[0], large = r.scale_band_sigma[4];  // scale 6: 2 log2(5) = 4.6 half octaves
  EXPECT_GT(large / small, 4.0 / 1.33) << small << " " << large;
  EXPECT_LT(large / small, 4.0 * 1.33) << small << " " << large;
  EXPECT_DOUBLE_EQ(r.scale_band_sigma[1], small);  // no keypoints there: the nearest measured band below
  EXPECT_DOUBLE_EQ(r.scale_band_sigma[7], large);
  const double e_plain = centreError(plain), e_weighted = centreError(r);
  EXPECT_LT(e_weighted, 0.8 * e_plain) << "camera centres " << e_weighted << " weighted by the measured noise, " << e_plain << " alike";
}

TEST(SfmPipeline, SyntheticCorridorRegistersEveryFrameAccurately) {
  SyntheticOptions so;
  so.frames = 40;
  Dataset data = generatedCorridor("sfm-corridor", so);
  for (auto& f : data.frames) f.id += 100;  // numbered as a frame range from 100 would number them
  const std::string d = data.root;
  const PipelineOutput out = runSfm(data, {{"pairs", "sequential"}, {"window", 6}, {"max_keypoints", 1500}}, d);
  EXPECT_EQ(out.trajectory.size(), 40u);
  // The pair that started the model: its positions in the run's frames and the dataset's numbers.
  const nlohmann::json& init = out.extra["initial_pair"];
  ASSERT_EQ(init["images"].size(), 2u) << out.extra.dump();
  for (int k = 0; k < 2; ++k) EXPECT_EQ(init["frames"][k].get<int>(), init["images"][k].get<int>() + 100) << init.dump();
  EXPECT_GT(init["median_parallax_deg"].get<double>(), 0.0);
  EvalOptions eo;
  const EvalResult r = evaluate(data.groundTruth(), out.trajectory, eo);
  // The 40-frame walk is about 1.8 m long: the baseline recovers it to within 1 cm.
  EXPECT_LT(r.ape_translation.rmse, 0.01) << "ATE rmse " << r.ape_translation.rmse;
  EXPECT_LT(r.ape_rotation_deg.rmse, 1.0);
  ASSERT_TRUE(out.cloud.has_value());
  EXPECT_GT(out.cloud->size(), 1000u);
  EXPECT_TRUE(std::filesystem::exists(d + "/model/images.txt"));
  EXPECT_TRUE(std::filesystem::exists(d + "/model/points3D.txt"));
  expectStages(out, {"features", "matching", "verification", "mapping", "ba"});
}

// The sfm defaults before #42 (rev f07ad55; docs/pipelines.md "One default for every scene kind"):
// the setting a test measured its bounds in when its subject is a mapper option, not the default.
nlohmann::json v0Front() {
  return {{"max_keypoints", 4000},    {"octaves", 4},
          {"upsample", "off"},        {"checks", 64},
          {"verify_px", 1.0},         {"min_inliers", 30},
          {"guided_matching", false}, {"refine_keypoints", false},
          {"min_track_length", 2},    {"local_ba_iterations", 50},
          {"huber_px", 1.0}};
}

TEST(SfmPipeline, TrackCompletionAddsObservationsBack) {
  // With looser registration thresholds some true observations are rejected while the cameras are
  // rough; track completion adds them back once the adjusted cameras reproject them well. Measured
  // with the defaults before #42 (v0Front); with today's (v9), 85 observations are added and the
  // ATE is 5.9 mm with, 5.2 mm without: complete_tracks is not a default.
  SyntheticOptions so;
  so.frames = 16;
  so.width = 480;
  so.height = 360;
  so.focal = 393.75;
  const Dataset data = generatedCorridor("sfm-complete", so);
  const std::string d = data.root;
  double ate[2];
  int completed[2];
  for (int on = 0; on < 2; ++on) {
    nlohmann::json params = v0Front();
    params.update({{"pairs", "sequential"}, {"window", 5}, {"max_keypoints", 1200}, {"complete_tracks", on == 1}});
    const PipelineOutput out = runSfm(data, params, d);
    ASSERT_EQ(out.trajectory.size(), 16u);
    ate[on] = evaluate(data.groundTruth(), out.trajectory, EvalOptions()).ape_translation.rmse;
    completed[on] = out.extra.value("completed_observations", -1);
  }
  std::printf("track completion: %d observations added, ATE %.3f mm with, %.3f mm without\n", completed[1], ate[1] * 1e3, ate[0] * 1e3);
  EXPECT_EQ(completed[0], 0);
  EXPECT_GT(completed[1], 0);
  EXPECT_LT(ate[1], 0.01) << "with track completion";
  // Measured (deterministic): 22 observations added, 4.382 mm with against 4.658 mm without. A
  // completion that ignored the reprojection threshold adds 105 (tried; the ATE does not show it
  // here, the tracks of this synthetic scene being mostly right).
  EXPECT_LE(ate[1], ate[0]) << "track completion must not make the reconstruction worse";
  EXPECT_LE(completed[1], 40) << "only the observations the adjusted cameras reproject within the threshold";
}

// Guided matching's matches are weak links (VerifiedPair::weak_from): on a dense sequential
// window (every frame paired with its 6 neighbours, as 7-Scenes is) they extend tracks and never
// make one ambiguous, so the ambiguous components are exactly those of the verified matches
// alone, and there are more track features. As strong links they chained tracks into ambiguous
// components that were dropped: on 7-Scenes (every 4th of 600 frames, 3 seeds) 56-98 of 150
// frames registered instead of all 150 (docs/pipelines.md).
TEST(SfmPipeline, GuidedMatchesExtendTracksWithoutMakingThemAmbiguous) {
  SyntheticOptions so;
  so.frames = 20;
  so.width = 320;
  so.height = 240;
  const Dataset data = generatedCorridor("sfm-guided-weak", so);
  const std::string d = data.root;
  nlohmann::json params = {{"pairs", "sequential"}, {"window", 6}, {"max_keypoints", 1500}, {"guided_matching", false}};
  const PipelineOutput plain = runSfm(data, params, d);
  params["guided_matching"] = true;
  const PipelineOutput guided = runSfm(data, params, d);
  EXPECT_EQ(guided.extra.at("ambiguous_tracks"), plain.extra.at("ambiguous_tracks"));
  EXPECT_GT(guided.extra.at("track_features").get<int>(), plain.extra.at("track_features").get<int>());
  EXPECT_EQ(guided.trajectory.size(), 20u);
  // guided_skip_planar: the pairs a homography explains (on this corridor's short baselines) are
  // not matched again; the others are, and the counts add up to the pairs guided before.
  const int all_guided = guided.extra.at("pairs_guided");
  EXPECT_GT(all_guided, 0);
  EXPECT_FALSE(guided.extra.contains("pairs_planar_unguided"));
  params["guided_skip_planar"] = true;
  const PipelineOutput skipped = runSfm(data, params, d);
  const int planar = skipped.extra.at("pairs_planar_unguided");
  std::printf("pairs guided %d; with guided_skip_planar %d, %d left out as planar\n", all_guided, skipped.extra.at("pairs_guided").get<int>(),
              planar);
  EXPECT_GT(planar, 0);
  EXPECT_EQ(skipped.extra.at("pairs_guided").get<int>() + planar, all_guided);
  EXPECT_LT(skipped.extra.at("track_features").get<int>(), guided.extra.at("track_features").get<int>());
  EXPECT_EQ(skipped.trajectory.size(), 20u);
}

// refine_keypoints: the tracks' keypoints aligned by their pixels before mapping. On a small
// courtyard most track keypoints align, they move by a fraction of a pixel, and the trajectory is
// more accurate than from the keypoints as detected.
TEST(SfmPipeline, KeypointsAlignedByTheirPixels) {
  const Dataset data = smallCourtyard("sfm-refine-data", 24, 720, 480);
  double ate[2];
  for (int on = 0; on < 2; ++on) {
    const std::string d = scratchDir(on ? "sfm-refine-on" : "sfm-refine-off");
    const PipelineOutput out = runSfm(
        data, {{"pairs", "sequential"}, {"window", 4}, {"max_keypoints", 3000}, {"ratio", 0.75}, {"verify_px", 3.0}, {"refine_keypoints", on == 1}},
        d);
    ASSERT_EQ(out.trajectory.size(), 24u);
    ate[on] = evaluate(data.groundTruth(), out.trajectory, EvalOptions()).ape_translation.rmse;
    if (!on) {
      EXPECT_FALSE(out.extra.contains("keypoint_refinement"));
      continue;
    }
    expectStages(out, {"features", "matching", "verification", "keypoint_refinement", "mapping", "ba"});
    const nlohmann::json& k = out.extra.at("keypoint_refinement");
    EXPECT_GT(k.at("features").get<double>(), 1000) << k.dump();
    EXPECT_GT(k.at("aligned").get<double>(), 0.6 * k.at("features").get<double>()) << k.dump();
    EXPECT_GT(k.at("median_shift_px").get<double>(), 0.05) << k.dump();
    EXPECT_LT(k.at("median_shift_px").get<double>(), 1.5) << k.dump();
  }
  std::printf("keypoints aligned: ATE %.3f mm, as detected %.3f mm\n", ate[1] * 1e3, ate[0] * 1e3);
  // Measured: 26.7 mm aligned against 34.4 mm as detected (14,010 of 17,538 track keypoints aligned,
  // median shift 0.45 px).
  EXPECT_LT(ate[1], 0.9 * ate[0]) << "aligned keypoints must make the trajectory more accurate";
  // Its options mean nothing without it.
  EXPECT_NE(paramsError(nlohmann::json{{"refine_keypoints", false}, {"refine_extent", 2}})
                .find("pipelines[0].params.refine_extent: refine_extent is an option of refine_keypoints"),
            std::string::npos)
      << paramsError(nlohmann::json{{"refine_keypoints", false}, {"refine_extent", 2}});
  EXPECT_EQ(paramsError(nlohmann::json{{"refine_keypoints", true}, {"refine_min_ncc", 0.9}}), "");
}

TEST(SfmPipeline, ImagesOfDifferentSizes) {
  // A Strecha-layout set made from the corridor in which every other image is 3/4 the size
  // (with its own camera file), written as EXIF-less JPEGs, one of them grey: every image loads
  // with its own intrinsics and registers.
  SyntheticOptions so;
  so.frames = 14;
  const Dataset src = generatedCorridor("sfm-sizes-src", so);
  const std::string d = scratchDir("sfm-sizes");
  std::filesystem::create_directories(d + "/images");
  std::filesystem::create_directories(d + "/gt_dense_cameras");
  for (std::size_t i = 0; i < src.frames.size(); ++i) {
    cv::Mat img = loadImage(src, i);
    Intrinsics K = src.K;
    if (i % 2 == 1) {
      K = src.K.scaled(0.75);
      cv::resize(img, img, cv::Size(K.width, K.height), 0, 0, cv::INTER_AREA);
    }
    if (i == 4) cv::cvtColor(img, img, cv::COLOR_BGR2GRAY);
    char name[32];
    std::snprintf(name, sizeof name, "%04zu.jpg", i);
    cv::imwrite(d + "/images/" + name, img, {cv::IMWRITE_JPEG_QUALITY, 95});
    const Pose& T = *src.frames[i].gt;
    std::ostringstream cam;
    cam.precision(12);
    cam << K.fx << " 0 " << K.cx << "\n0 " << K.fy << " " << K.cy << "\n0 0 1\n0 0 0\n";
    for (int r = 0; r < 3; ++r) cam << T(r, 0) << " " << T(r, 1) << " " << T(r, 2) << "\n";
    cam << T(0, 3) << " " << T(1, 3) << " " << T(2, 3) << "\n" << K.width << " " << K.height << "\n";
    writeText(d + "/gt_dense_cameras", std::string(name) + ".camera", cam.str());
  }
  const Dataset data = loadFolder("strecha", d, "sizes");
  ASSERT_TRUE(data.perFrameIntrinsics());
  EXPECT_EQ(data.intrinsics(1).width, 480);
  EXPECT_EQ(loadGray(data, 1).cols, 480);
  EXPECT_EQ(loadGray(data, 2).cols, 640);
  EXPECT_EQ(loadImage(data, 4).channels(), 3);  // a grey JPEG loads as colour for the cloud
  const PipelineOutput out = runSfm(data, {{"pairs", "sequential"}, {"window", 5}, {"max_keypoints", 1500}}, d);
  EXPECT_EQ(out.trajectory.size(), 14u);
  const EvalResult r = evaluate(data.groundTruth(), out.trajectory, EvalOptions());
  EXPECT_LT(r.ape_translation.rmse, 0.01) << "ATE rmse " << r.ape_translation.rmse;
  const ColmapModel m = readColmapModel(d + "/model");
  EXPECT_EQ(m.cameras.size(), 8u);  // the reference camera and one per smaller image
  // A pipeline that needs one camera says so (checked before any run: Runner.PipelineRequirements...).
  auto colmap = createPipeline("colmap", Params(nlohmann::json::object(), "params"));
  EXPECT_NE(colmap->unmetRequirement(data).find("intrinsics of their own"), std::string::npos);
  EXPECT_EQ(createPipeline("sfm", Params(nlohmann::json::object(), "params"))->unmetRequirement(data), "");
}

TEST(SfmPipeline, StrechaFountainAtQuarterResolution) {
  const std::string root = sharedDir() + "/datasets/strecha/fountain-P11";
  if (!std::filesystem::exists(root)) GTEST_SKIP() << "../shared/datasets is absent: Strecha check skipped";
  DatasetSpec spec;
  spec.name = "fountain";
  spec.type = "strecha";
  spec.path = root;
  spec.resize = 0.25;
  const Dataset data = loadDataset(spec);
  const PipelineOutput out = runSfm(data, {{"max_keypoints", 3000}}, scratchDir("sfm-strecha"));
  EXPECT_EQ(out.trajectory.size(), 11u);
  const EvalResult r = evaluate(data.groundTruth(), out.trajectory, EvalOptions());
  EXPECT_LT(r.ape_translation.rmse, 0.03) << "ATE rmse " << r.ape_translation.rmse;  // at 768x512
}

// A database in COLMAP's schema (the tables and columns the reader uses), written here.
struct TestDb {
  sqlite3* db = nullptr;
  explicit TestDb(const std::string& path) {
    std::filesystem::remove(path);
    EXPECT_EQ(sqlite3_open(path.c_str(), &db), SQLITE_OK);
    exec(
        "CREATE TABLE images (image_id INTEGER PRIMARY KEY, name TEXT, camera_id INTEGER);"
        "CREATE TABLE keypoints (image_id INTEGER PRIMARY KEY, rows INTEGER, cols INTEGER, data BLOB);"
        "CREATE TABLE descriptors (image_id INTEGER PRIMARY KEY, rows INTEGER, cols INTEGER, data BLOB);"
        "CREATE TABLE matches (pair_id INTEGER PRIMARY KEY, rows INTEGER, cols INTEGER, data BLOB);"
        "CREATE TABLE two_view_geometries (pair_id INTEGER PRIMARY KEY, rows INTEGER, cols INTEGER, data BLOB, config INTEGER);");
  }
  ~TestDb() { sqlite3_close(db); }
  void exec(const std::string& sql) { ASSERT_EQ(sqlite3_exec(db, sql.c_str(), nullptr, nullptr, nullptr), SQLITE_OK) << sqlite3_errmsg(db); }
  void blobRow(const std::string& sql, long long id, long long rows, long long cols, const void* data, int bytes, int config = -1) {
    sqlite3_stmt* st = nullptr;
    ASSERT_EQ(sqlite3_prepare_v2(db, sql.c_str(), -1, &st, nullptr), SQLITE_OK) << sqlite3_errmsg(db);
    sqlite3_bind_int64(st, 1, id);
    sqlite3_bind_int64(st, 2, rows);
    sqlite3_bind_int64(st, 3, cols);
    sqlite3_bind_blob(st, 4, data, bytes, SQLITE_TRANSIENT);
    if (config >= 0) sqlite3_bind_int(st, 5, config);
    EXPECT_EQ(sqlite3_step(st), SQLITE_DONE) << sqlite3_errmsg(db);
    sqlite3_finalize(st);
  }
};

long long pairId(long long a, long long b) { return 2147483647LL * a + b; }

std::string errorOf(const std::string& path) {
  try {
    readColmapDatabase(path);
  } catch (const std::exception& e) {
    return e.what();
  }
  return "";
}

TEST(ColmapDatabase, KeypointsInTheHarnessConventionAndVerifiedPairs) {
  const std::string path = scratchDir("colmap-db") + "/database.db";
  {
    TestDb t(path);
    t.exec("INSERT INTO images VALUES (1, 'a.png', 1), (2, 'b.png', 1), (3, 'c.png', 1);");
    // x y a11 a12 a21 a22: an affine shape of scale 2 (COLMAP's FeatureKeypoint::ComputeScale).
    const float ka[3][6] = {{10.5f, 20.5f, 2, 0, 0, 2}, {0.5f, 0.5f, 0, -3, 3, 0}, {100.25f, 7.75f, 1, 0, 0, 1}};
    const float kb[2][4] = {{30.5f, 40.5f, 4, 0.1f}, {1.5f, 2.5f, 1.5f, 0}};
    t.blobRow("INSERT INTO keypoints VALUES (?, ?, ?, ?)", 1, 3, 6, ka, sizeof ka);
    t.blobRow("INSERT INTO keypoints VALUES (?, ?, ?, ?)", 2, 2, 4, kb, sizeof kb);
    t.blobRow("INSERT INTO keypoints VALUES (?, ?, ?, ?)", 3, 0, 6, nullptr, 0);
    std::vector<std::uint8_t> da(3 * 128), db2(2 * 128);
    for (std::size_t k = 0; k < da.size(); ++k) da[k] = static_cast<std::uint8_t>(k % 251);
    t.blobRow("INSERT INTO descriptors VALUES (?, ?, ?, ?)", 1, 3, 128, da.data(), static_cast<int>(da.size()));
    t.blobRow("INSERT INTO descriptors VALUES (?, ?, ?, ?)", 2, 2, 128, db2.data(), static_cast<int>(db2.size()));
    t.blobRow("INSERT INTO descriptors VALUES (?, ?, ?, ?)", 3, 0, 128, nullptr, 0);
    const std::uint32_t m[2][2] = {{0, 1}, {2, 0}};
    t.blobRow("INSERT INTO matches VALUES (?, ?, ?, ?)", pairId(1, 2), 2, 2, m, sizeof m);
    t.blobRow("INSERT INTO matches VALUES (?, ?, ?, ?)", pairId(1, 3), 0, 2, nullptr, 0);
    t.blobRow("INSERT INTO two_view_geometries VALUES (?, ?, ?, ?, ?)", pairId(1, 2), 2, 2, m, sizeof m, 2);
    t.blobRow("INSERT INTO two_view_geometries VALUES (?, ?, ?, ?, ?)", pairId(1, 3), 0, 2, nullptr, 0, 1);  // degenerate: no inliers
  }
  const ColmapDatabase db = readColmapDatabase(path);
  ASSERT_EQ(db.images.size(), 3u);
  EXPECT_EQ(db.images[1].name, "b.png");
  ASSERT_EQ(db.images[0].keypoints.size(), 3u);
  // COLMAP's first pixel centre is (0.5, 0.5), the harness's (0, 0).
  EXPECT_EQ(db.images[0].keypoints[0], Eigen::Vector2d(10, 20));
  EXPECT_EQ(db.images[0].keypoints[1], Eigen::Vector2d(0, 0));
  EXPECT_EQ(db.images[0].keypoints[2], Eigen::Vector2d(99.75, 7.25));
  EXPECT_FLOAT_EQ(db.images[0].scales[0], 2);
  EXPECT_FLOAT_EQ(db.images[0].scales[1], 3);
  EXPECT_FLOAT_EQ(db.images[1].scales[0], 4);
  EXPECT_TRUE(db.images[2].keypoints.empty());
  EXPECT_EQ(db.matched_pairs, 1u);
  ASSERT_EQ(db.pairs.size(), 1u);
  EXPECT_EQ(db.pairs[0].image_a, 1);
  EXPECT_EQ(db.pairs[0].image_b, 2);
  EXPECT_EQ(db.pairs[0].config, 2);
  EXPECT_EQ(db.pairs[0].inliers, (std::vector<std::pair<int, int>>{{0, 1}, {2, 0}}));
  EXPECT_TRUE(db.images[0].descriptors.empty());  // read only when asked for
  const ColmapDatabase with = readColmapDatabase(path, true);
  ASSERT_EQ(with.images[0].descriptors.size(), 3u * 128u);
  EXPECT_EQ(with.images[0].descriptors[300], 300 % 251);
  EXPECT_EQ(with.images[1].descriptors.size(), 2u * 128u);

  // A match into a keypoint image 2 does not have, and a blob shorter than its rows say.
  {
    TestDb t(path);
    t.exec("INSERT INTO images VALUES (1, 'a.png', 1), (2, 'b.png', 1);");
    const float k[6] = {1, 1, 1, 0, 0, 1};
    t.blobRow("INSERT INTO keypoints VALUES (?, ?, ?, ?)", 1, 1, 6, k, sizeof k);
    t.blobRow("INSERT INTO keypoints VALUES (?, ?, ?, ?)", 2, 1, 6, k, sizeof k);
    const std::uint32_t m[2] = {0, 1};
    t.blobRow("INSERT INTO two_view_geometries VALUES (?, ?, ?, ?, ?)", pairId(1, 2), 1, 2, m, sizeof m, 2);
  }
  EXPECT_NE(errorOf(path).find(path + ": two_view_geometries of images 1 and 2, row 0: a keypoint index out of range"), std::string::npos)
      << errorOf(path);
  {
    TestDb t(path);
    t.exec("INSERT INTO images VALUES (1, 'a.png', 1);");
    const float k[6] = {1, 1, 1, 0, 0, 1};
    t.blobRow("INSERT INTO keypoints VALUES (?, ?, ?, ?)", 1, 1, 6, k, sizeof k);
    const std::vector<std::uint8_t> d(2 * 128, 7);
    t.blobRow("INSERT INTO descriptors VALUES (?, ?, ?, ?)", 1, 2, 128, d.data(), static_cast<int>(d.size()));
  }
  EXPECT_TRUE(throwsWith<std::exception>([&] { readColmapDatabase(path, true); }, path + ": descriptors of image_id 1: 2 x 128 (1 x 128 expected)"))
      << "descriptors of another count were read";
  {
    TestDb t(path);
    t.exec("INSERT INTO images VALUES (1, 'a.png', 1);");
    const float k[6] = {1, 1, 1, 0, 0, 1};
    t.blobRow("INSERT INTO keypoints VALUES (?, ?, ?, ?)", 1, 2, 6, k, sizeof k);
  }
  EXPECT_NE(errorOf(path).find(path + ": keypoints of image_id 1: a blob of 24 bytes for 2 x 6 values"), std::string::npos) << errorOf(path);
  std::filesystem::remove(path);
  { std::ofstream(path) << "not a database\n"; }
  EXPECT_NE(errorOf(path).find(path + ": "), std::string::npos) << errorOf(path);
}

// OpenCV's SIFT with the cap COLMAP's SIFT uses (the largest keypoints) and RootSIFT descriptors:
// the corridor reconstructed, every frame registered; at most max_keypoints per image.
TEST(SfmPipeline, SiftWithTheLargestKeypointsAndRootSift) {
  SyntheticOptions so;
  so.frames = 12;
  const Dataset data = generatedCorridor("sfm-sift-largest", so);
  const PipelineOutput out =
      runSfm(data, {{"detector", "sift"}, {"keep", "largest"}, {"root_sift", true}, {"max_keypoints", 800}, {"pairs", "sequential"}, {"window", 4}},
             scratchDir("sfm-sift-largest-run"));
  EXPECT_EQ(out.trajectory.size(), 12u);
  EXPECT_LE(out.extra["keypoints_mean"].get<double>(), 800.0);
  EXPECT_GT(out.extra["keypoints_mean"].get<double>(), 700.0);
  const EvalResult r = evaluate(data.groundTruth(), out.trajectory, EvalOptions());
  EXPECT_LT(r.ape_translation.rmse, 0.01) << "ATE rmse " << r.ape_translation.rmse;
}

// The mapper on COLMAP's front end: every frame registered, and the model's 2D points are
// COLMAP's keypoints exactly (the pixel conventions meet).
TEST(SfmPipeline, RunsItsMapperOnColmapsFrontEnd) {
  if (!programAvailable("colmap")) GTEST_SKIP() << "colmap is not installed (scripts/install-deps.sh installs it)";
  SyntheticOptions so;
  so.frames = 16;
  const Dataset data = generatedCorridor("sfm-colmap-front", so);
  const std::string d = scratchDir("sfm-colmap-front-run");
  const PipelineOutput out = runSfm(data, {{"detector", "colmap"}, {"pairs", "sequential"}, {"window", 5}, {"max_keypoints", 1500}}, d);
  EXPECT_EQ(out.trajectory.size(), 16u);
  const EvalResult r = evaluate(data.groundTruth(), out.trajectory, EvalOptions());
  EXPECT_LT(r.ape_translation.rmse, 0.01) << "ATE rmse " << r.ape_translation.rmse;
  expectStages(out, {"extraction", "matching", "verification", "mapping", "ba"});
  const ColmapDatabase db = readColmapDatabase(d + "/work/colmap/database.db");
  EXPECT_EQ(out.extra["pairs_verified"].get<std::size_t>() <= db.pairs.size(), true);
  const ColmapModel m = readColmapModel(d + "/model");
  ASSERT_EQ(m.images.size(), 16u);
  for (const ColmapImage& im : m.images) {
    // The model names frames by their files, COLMAP's database by their position (000003.png).
    std::size_t frame = 0;
    while (frame < data.frames.size() && std::filesystem::path(data.frames[frame].image).filename() != im.name) ++frame;
    const auto it = std::find_if(db.images.begin(), db.images.end(), [&](const ColmapDatabaseImage& x) { return std::stoul(x.name) == frame; });
    ASSERT_NE(it, db.images.end()) << im.name;
    ASSERT_EQ(im.points2d.size(), it->keypoints.size());
    for (std::size_t k = 0; k < im.points2d.size(); ++k) {
      EXPECT_NEAR(im.points2d[k][0], it->keypoints[k].x() + 0.5, 1e-9);
      EXPECT_NEAR(im.points2d[k][1], it->keypoints[k].y() + 0.5, 1e-9);
    }
  }
  // COLMAP's keypoints and descriptors with the baseline's matching and verification.
  const PipelineOutput feat =
      runSfm(data, {{"detector", "colmap-features"}, {"pairs", "sequential"}, {"window", 5}, {"max_keypoints", 1500}}, d + "/features");
  EXPECT_EQ(feat.trajectory.size(), 16u);
  const EvalResult rf = evaluate(data.groundTruth(), feat.trajectory, EvalOptions());
  EXPECT_LT(rf.ape_translation.rmse, 0.01) << "ATE rmse " << rf.ape_translation.rmse;
  const ColmapDatabase fdb = readColmapDatabase(d + "/features/work/colmap/database.db");
  std::size_t keypoints = 0;
  for (const ColmapDatabaseImage& im : fdb.images) keypoints += im.keypoints.size();
  EXPECT_DOUBLE_EQ(feat.extra["keypoints_mean"].get<double>(), static_cast<double>(keypoints) / 16.0);
  EXPECT_TRUE(fdb.pairs.empty());  // COLMAP matched nothing: the matches are the baseline's
  // bench features-compare reads the same database (images by position): COLMAP's keypoints beside
  // SURF's and OpenCV's SIFT, matched the same way and measured against the truth.
  const CliRun fc = bench({"features-compare", "--type", "tum", "--path", data.root, "--pairs", "3", "--max-keypoints", "1500", "--colmap-database",
                           d + "/features/work/colmap/database.db"},
                          d + "/fc.log");
  ASSERT_EQ(fc.code, 0) << fc.output;
  std::size_t first4 = 0, turned = 0;
  for (const ColmapDatabaseImage& im : fdb.images) {
    if (std::stoul(im.name) < 4) first4 += im.keypoints.size();
    ASSERT_EQ(im.orientations.size(), im.keypoints.size());
    for (float a : im.orientations) {
      EXPECT_LE(std::abs(a), M_PI + 1e-6);
      turned += std::abs(a) > 0.1;
    }
  }
  EXPECT_GT(turned, keypoints / 4) << "COLMAP's keypoints have orientations (from their affine shape)";
  const auto row = fc.output.find("sift (colmap)");
  ASSERT_NE(row, std::string::npos) << fc.output;
  const std::vector<std::string> f = splitFields(fc.output.substr(row + 13, fc.output.find('\n', row) - row - 13));
  ASSERT_EQ(f.size(), 4u) << fc.output;  // (database), keypoints, matches, verified
  EXPECT_EQ(f[0], "(database)") << "no time of ours for keypoints read from the database";
  EXPECT_NEAR(std::stod(f[1]), static_cast<double>(first4) / 4.0, 0.5) << fc.output;
  EXPECT_GT(std::stod(f[3]), 50) << "verified matches per pair\n" << fc.output;
  const auto mixed = fc.output.find("opencv@colmap");  // OpenCV's descriptor at COLMAP's keypoints
  ASSERT_NE(mixed, std::string::npos) << fc.output;
  const std::vector<std::string> g = splitFields(fc.output.substr(mixed + 13, fc.output.find('\n', mixed) - mixed - 13));
  ASSERT_EQ(g.size(), 4u) << fc.output;
  EXPECT_GT(std::stod(g[3]), 50) << "verified matches per pair\n" << fc.output;
  const auto truth = fc.output.find("sift (colmap)", fc.output.find("against the ground truth"));
  ASSERT_NE(truth, std::string::npos) << fc.output;
  const auto median = fc.output.find("median ", truth);
  ASSERT_NE(median, std::string::npos) << fc.output;
  EXPECT_LT(std::stod(fc.output.substr(median + 7)), 1.0) << "COLMAP's matches against the truth (px)\n" << fc.output;
  EXPECT_NE(bench({"features-compare", "--type", "tum", "--path", data.root, "--pairs", "3", "--colmap-database", d + "/work/colmap/missing.db"},
                  d + "/fc2.log")
                .code,
            0);
  // The baseline's own matching options mean nothing there.
  EXPECT_NE(paramsError(nlohmann::json{{"detector", "colmap"}, {"ratio", 0.8}})
                .find("pipelines[0].params.ratio: ratio is an option of the baseline's own matching"),
            std::string::npos)
      << paramsError(nlohmann::json{{"detector", "colmap"}, {"ratio", 0.8}});
  // Nor which keypoints a cap keeps: COLMAP's SIFT chooses (the largest) itself.
  EXPECT_NE(paramsError(nlohmann::json{{"detector", "colmap-features"}, {"keep", "largest"}}).find("pipelines[0].params.keep: keep is an option"),
            std::string::npos)
      << paramsError(nlohmann::json{{"detector", "colmap-features"}, {"keep", "largest"}});
  EXPECT_EQ(paramsError(nlohmann::json{{"detector", "sift"}, {"keep", "largest"}, {"root_sift", true}}), "");
  EXPECT_NE(paramsError(nlohmann::json{{"keep", "largest"}, {"max_keypoints", 0}}).find("pipelines[0].params.keep: keep chooses the keypoints"),
            std::string::npos);
  EXPECT_NE(paramsError(nlohmann::json{{"root_sift", true}}).find("pipelines[0].params.root_sift: root_sift: true is an option of detector: sift"),
            std::string::npos);
}

// The other half: this front end's keypoints and verified matches in COLMAP's mapper, through a
// database COLMAP created. The database holds them as written (read back exactly, in COLMAP's
// pixel convention on disk), and COLMAP's model registers every view of a small courtyard.
TEST(SfmPipeline, ColmapsMapperOnItsFrontEnd) {
  if (!programAvailable("colmap")) GTEST_SKIP() << "colmap is not installed (scripts/install-deps.sh installs it)";
  const Dataset data = smallCourtyard("sfm-colmap-mapper-data", 30, 480, 320);
  const std::string d = scratchDir("sfm-colmap-mapper-run");
  const PipelineOutput out = runSfm(data, {{"mapper", "colmap"}, {"pairs", "sequential"}, {"window", 4}, {"max_keypoints", 1000}}, d);
  EXPECT_EQ(out.trajectory.size(), 30u);
  const EvalResult r = evaluate(data.groundTruth(), out.trajectory, EvalOptions());
  // The loop is about 7 m round; 5.4 cm here (the baseline's own mapper: 10 cm).
  EXPECT_LT(r.ape_translation.rmse, 0.1) << "ATE rmse " << r.ape_translation.rmse;
  expectStages(out, {"features", "matching", "verification", "database", "mapping", "convert"});
  const ColmapDatabase db = readColmapDatabase(d + "/work/colmap/database.db");
  ASSERT_EQ(db.images.size(), 30u);
  EXPECT_EQ(db.pairs.size(), out.extra["pairs_verified"].get<std::size_t>());
  EXPECT_GT(out.extra["points3d"].get<std::size_t>(), 1000u);
  // COLMAP's model lists every keypoint of an image as it read it: the database's, +0.5.
  std::string model;
  for (const auto& e : std::filesystem::directory_iterator(d + "/work/colmap"))
    if (e.path().filename().string().rfind("model_txt_", 0) == 0) model = e.path().string();
  ASSERT_FALSE(model.empty());
  const ColmapModel m = readColmapModel(model);
  std::size_t checked = 0;
  for (const ColmapImage& im : m.images) {
    const auto it = std::find_if(db.images.begin(), db.images.end(), [&](const ColmapDatabaseImage& x) { return x.name == im.name; });
    ASSERT_NE(it, db.images.end()) << im.name;
    ASSERT_EQ(im.points2d.size(), it->keypoints.size());
    for (std::size_t k = 0; k < im.points2d.size(); ++k, ++checked) {
      EXPECT_NEAR(im.points2d[k][0], it->keypoints[k].x() + 0.5, 1e-4);
      EXPECT_NEAR(im.points2d[k][1], it->keypoints[k].y() + 0.5, 1e-4);
    }
  }
  EXPECT_GT(checked, 10000u);
  EXPECT_NE(paramsError(nlohmann::json{{"mapper", "colmap"}, {"huber_px", 2}})
                .find("pipelines[0].params.huber_px: huber_px is an option of the baseline's mapper"),
            std::string::npos)
      << paramsError(nlohmann::json{{"mapper", "colmap"}, {"huber_px", 2}});
  EXPECT_NE(paramsError(nlohmann::json{{"mapper", "colmap"}, {"detector", "colmap"}}).find("use a pipeline of type colmap"), std::string::npos)
      << paramsError(nlohmann::json{{"mapper", "colmap"}, {"detector", "colmap"}});
}

TEST(SfmPipeline, BadParametersAreNamed) {
  EXPECT_TRUE(throwsWith<std::exception>(
      [&] {
        createPipeline("sfm", Params(nlohmann::json{{"windoww", 3}}, "pipelines[0].params"));
      },
      "pipelines[0].params.windoww: unknown option"));
  EXPECT_TRUE(throwsWith<std::exception>(
      [&] {
        createPipeline("sfm", Params(nlohmann::json{{"local_ba_iterations", 0}}, "pipelines[0].params"));
      },
      "local_ba_iterations must be at least 1"));
}

}  // namespace
}  // namespace bench
