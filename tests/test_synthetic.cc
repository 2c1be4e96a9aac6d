// The synthetic scenes: deterministic, geometrically consistent (depth, poses and mesh agree),
// textured enough for feature detectors, and loadable as a TUM dataset; the courtyard closes its loop.
#include <gtest/gtest.h>

#include <filesystem>
#include <opencv2/features2d.hpp>
#include <opencv2/imgproc.hpp>

#include "datasets/images.h"
#include "datasets/loaders/registry.h"
#include "datasets/synthetic/corridor_scene.h"
#include "datasets/synthetic/courtyard_scene.h"
#include "datasets/synthetic/renderer.h"
#include "datasets/synthetic/ring_scene.h"
#include "datasets/synthetic/generator.h"
#include "src/io/ply.h"
#include "src/util/error.h"
#include "src/util/text.h"
#include "tests/test_paths.h"

namespace bench {
namespace {
namespace fs = std::filesystem;

SyntheticOptions small() {
  SyntheticOptions o;
  o.frames = 12;
  o.width = 320;
  o.height = 240;
  return o;
}

Dataset generated(const std::string& name, const SyntheticOptions& o) {
  const std::string d = scratchDir(name);
  generateSynthetic(d, o);
  DatasetSpec s;
  s.name = name;
  s.type = "synthetic";
  s.path = d;
  s.synthetic = o;
  return loadDataset(s);
}

TEST(Synthetic, QuadNormalsFaceTheCorridor) {
  const CorridorScene s = makeCorridor(1);
  for (const Quad& q : s.quads) {
    if (q.door) continue;
    const Vec3 centre = q.origin + 0.5 * (q.axis_u + q.axis_v);
    const Vec3 middle(s.length / 2, 0, s.height / 2);  // the middle of the corridor
    EXPECT_GT(q.normal().dot(middle - centre), 0.0) << "quad at " << centre.transpose();
  }
}

TEST(Synthetic, DeterministicForASeed) {
  const Dataset a = generated("synth-a", small());
  const Dataset b = generated("synth-b", small());
  ASSERT_EQ(a.frames.size(), 12u);
  for (std::size_t i : {0u, 7u}) {
    EXPECT_EQ(readFile(a.frames[i].image), readFile(b.frames[i].image));
    EXPECT_EQ(readFile(a.frames[i].depth), readFile(b.frames[i].depth));
  }
  SyntheticOptions o = small();
  o.seed = 2;
  const Dataset c = generated("synth-c", o);
  EXPECT_NE(readFile(a.frames[3].image), readFile(c.frames[3].image));
}

// Pixels of frame a (every 11th) lie on the mesh, and where frame b sees them unoccluded it sees
// them at the same depth: the share of those that agree, and how many frame b sees. `open_sky`:
// pixels that see nothing (depth 0, the sky) are allowed, but not more than `max_sky` of them.
struct Agreement {
  int checked = 0, consistent = 0;
};
Agreement depthAgrees(const Dataset& d, std::size_t a, std::size_t b, bool open_sky = false, double max_sky = 0.5) {
  const TriangleMesh mesh = readPlyMesh(d.reference_mesh);
  std::vector<std::pair<Vec3, double>> planes;  // of the mesh triangles
  for (const auto& t : mesh.triangles) {
    const Vec3 p = mesh.vertices[t[0]], q = mesh.vertices[t[1]], r = mesh.vertices[t[2]];
    const Vec3 n = (q - p).cross(r - p).normalized();
    planes.emplace_back(n, n.dot(p));
  }
  const cv::Mat depth_a = loadDepth(d, a), depth_b = loadDepth(d, b);
  const Pose Ta = *d.frames[a].gt, Tb = *d.frames[b].gt;
  Agreement r;
  int sky = 0, pixels = 0;
  for (int y = 5; y < depth_a.rows; y += 11)
    for (int x = 5; x < depth_a.cols; x += 11) {
      const double z = depth_a.at<float>(y, x);
      ++pixels;
      if (z <= 0) {
        ++sky;
        if (!open_sky) ADD_FAILURE() << "frame " << a << " pixel " << x << "," << y << " sees nothing";
        continue;
      }
      const Vec3 pc((x - d.K.cx) / d.K.fx * z, (y - d.K.cy) / d.K.fy * z, z);
      const Vec3 pw = Ta.block<3, 3>(0, 0) * pc + Ta.block<3, 1>(0, 3);
      double best = 1e9;
      for (const auto& [n, off] : planes) best = std::min(best, std::abs(n.dot(pw) - off));
      EXPECT_LT(best, 2e-3 * std::max(1.0, z / 3)) << "frame " << a << " pixel " << x << "," << y << " lies off the mesh";
      const Vec3 q = inverseRigid(Tb).block<3, 3>(0, 0) * pw + inverseRigid(Tb).block<3, 1>(0, 3);
      if (q.z() <= 0.1) continue;
      const int u = static_cast<int>(std::lround(d.K.fx * q.x() / q.z() + d.K.cx));
      const int v = static_cast<int>(std::lround(d.K.fy * q.y() / q.z() + d.K.cy));
      if (u < 0 || v < 0 || u >= depth_b.cols || v >= depth_b.rows) continue;
      ++r.checked;
      if (std::abs(depth_b.at<float>(v, u) - q.z()) < 0.02 * q.z()) ++r.consistent;
    }
  EXPECT_LT(sky, max_sky * pixels) << "frame " << a << " sees mostly sky";
  return r;
}

TEST(Synthetic, DepthPosesAndMeshAgree) {
  const Dataset d = generated("synth-geo", small());
  EXPECT_DOUBLE_EQ(d.depth_scale, 1.0 / 5000.0);
  ASSERT_FALSE(d.reference_mesh.empty());
  ASSERT_FALSE(d.model.empty());
  ASSERT_GT(readPlyMesh(d.reference_mesh).triangles.size(), 20u);
  const Agreement r = depthAgrees(d, 0, 5);
  ASSERT_GT(r.checked, 50);
  EXPECT_GT(r.consistent, 0.9 * r.checked);
}

SyntheticOptions smallCourtyard() {
  SyntheticOptions o = SyntheticOptions::defaultsFor("courtyard");
  o.frames = 24;
  o.width = 360;
  o.height = 240;
  return o;
}

TEST(Synthetic, CourtyardClosesItsLoop) {
  const SyntheticOptions o = smallCourtyard();
  const Dataset d = generated("synth-yard", o);
  ASSERT_EQ(d.frames.size(), 24u);
  EXPECT_TRUE(d.model.empty()) << "the courtyard has no door model";
  ASSERT_FALSE(d.reference_mesh.empty());
  // Geometry consistent between neighbours, and the last view sees much of what the first saw
  // (the loop), while the view half way round sees none of it.
  for (const auto& [a, b] : {std::pair<std::size_t, std::size_t>{0, 1}, {23, 0}, {0, 23}}) {
    const Agreement r = depthAgrees(d, a, b, true);
    EXPECT_GT(r.checked, 200) << a << " -> " << b;
    EXPECT_GT(r.consistent, 0.85 * r.checked) << a << " -> " << b;
  }
  EXPECT_EQ(depthAgrees(d, 0, 12, true).consistent, 0);
  // One loop: the camera comes back to where it started, and its heading winds once round.
  const Pose &first = *d.frames.front().gt, &last = *d.frames.back().gt;
  EXPECT_LT((first.block<3, 1>(0, 3) - last.block<3, 1>(0, 3)).norm(), 1.5);
  double turned = 0;
  for (std::size_t i = 0; i < d.frames.size(); ++i) {
    const Vec3 za = d.frames[i].gt->block<3, 1>(0, 2), zb = d.frames[(i + 1) % d.frames.size()].gt->block<3, 1>(0, 2);
    const double step = std::atan2(za.x() * zb.y() - za.y() * zb.x(), za.x() * zb.x() + za.y() * zb.y());
    EXPECT_GT(step, 0.1) << "a wide baseline: each view turns on by more than 6 degrees";
    turned += step;
  }
  EXPECT_NEAR(turned, 2 * M_PI, 1e-9);
}

// Culling the quads a camera sees from behind is safe only where the scene is closed: rendering
// every quad gives the same image, to the byte.
TEST(Synthetic, CourtyardRendersTheSameWithoutCulling) {
  CourtyardScene yard = makeCourtyard(3);
  const Intrinsics K{300, 300, 179.5, 119.5, 360, 240};
  for (double s : {0.0, 0.3, 0.62}) {
    const Pose T = courtyardCameraPose(yard, s);
    yard.one_sided = true;
    const RenderedView a = renderView(yard, K, T);
    yard.one_sided = false;
    const RenderedView b = renderView(yard, K, T);
    EXPECT_EQ(cv::norm(a.color, b.color, cv::NORM_INF), 0.0) << s;
    EXPECT_EQ(cv::norm(a.depth, b.depth, cv::NORM_INF), 0.0) << s;
    EXPECT_GT(cv::countNonZero(a.depth > 0), 0.75 * 360 * 240) << "most pixels see a wall or the ground";
  }
}

// The ring (#42): an object on a turntable seen from a circle of views, each the same distance
// from it, a fixed step apart in azimuth, all looking at it; the geometry (prism sides and
// triangle caps) consistent between neighbours; the texture option sets the contrast.
TEST(Synthetic, RingCirclesItsObject) {
  SyntheticOptions o = SyntheticOptions::defaultsFor("ring");
  EXPECT_EQ(o.frames, 16);
  EXPECT_EQ(o.width, 640);
  EXPECT_EQ(o.focal, 1500);
  o.width = 320;
  o.height = 240;
  const Dataset d = generated("synth-ring", o);
  ASSERT_EQ(d.frames.size(), 16u);
  EXPECT_TRUE(d.model.empty());
  const RingScene scene = makeRing(o.seed, o.ring_object_size, o.ring_texture, 2 * M_PI / 16, o.focal * o.width / 640.0, o.height);
  for (std::size_t i = 0; i < d.frames.size(); ++i) {  // (the ground truth file has nine decimals)
    const Pose& T = *d.frames[i].gt;
    const Vec3 c = T.block<3, 1>(0, 3), z = T.block<3, 1>(0, 2);
    EXPECT_NEAR((c - scene.target).norm(), scene.distance, 1e-6) << i;
    EXPECT_LT((c + (scene.target - c).norm() * z - scene.target).norm(), 1e-6) << i << ": looks at the object";
    const Vec3 next = d.frames[(i + 1) % 16].gt->block<3, 1>(0, 3);
    const double step = std::atan2(c.x() * next.y() - c.y() * next.x(), c.x() * next.x() + c.y() * next.y());
    EXPECT_NEAR(step, 2 * M_PI / 16, 1e-6) << i;
    const Vec3 right = T.block<3, 1>(0, 0);
    EXPECT_NEAR(right.z(), 0.0, 1e-6) << i << ": no roll (the image's rows are level)";
  }
  for (const auto& [a, b] : {std::pair<std::size_t, std::size_t>{0, 1}, {5, 4}, {15, 0}}) {
    const Agreement r = depthAgrees(d, a, b, true, 0.85);
    EXPECT_GT(r.checked, 60) << a << " -> " << b;
    // (Less than the corridor's 0.9: 22.5 degrees round, the columns hide some of what the other view saw.)
    EXPECT_GT(r.consistent, 0.75 * r.checked) << a << " -> " << b;
  }
  // The object fills much of the view, the background is black (nothing there), every face and
  // cap lies on the mesh (checked above).
  const cv::Mat depth = loadDepth(d, 3);
  EXPECT_GT(cv::countNonZero(depth > 0), 0.2 * depth.total());
  EXPECT_LT(cv::countNonZero(depth > 0), 0.8 * depth.total());
  // A wider spacing; a weak texture has a fraction of the contrast on the object.
  SyntheticOptions w = o;
  w.frames = 4;
  w.ring_spacing = 30;
  w.ring_texture = 0.1;
  const Dataset weak = generated("synth-ring-weak", w);
  const Vec3 c0 = weak.frames[0].gt->block<3, 1>(0, 3), c3 = weak.frames[3].gt->block<3, 1>(0, 3);
  EXPECT_NEAR(std::atan2(c3.y(), c3.x()), M_PI / 2, 1e-6) << "three 30-degree steps";
  EXPECT_NEAR(std::atan2(c0.y(), c0.x()), 0.0, 1e-6);
  auto contrast = [](const Dataset& x, std::size_t i) {
    cv::Mat g = loadGray(x, i), m = loadDepth(x, i) > 0, mean, sd;
    cv::meanStdDev(g, mean, sd, m);
    return sd.at<double>(0);
  };
  // (Not a ninth: the parts' own colours differ whatever the texture.)
  EXPECT_LT(contrast(weak, 0), 0.5 * contrast(d, 0)) << contrast(weak, 0) << " against " << contrast(d, 0);
}

TEST(Synthetic, RingOptionsBelongToTheRing) {
  SyntheticOptions o;  // the corridor
  o.ring_texture = 0.2;
  EXPECT_THROW(o.validate(""), Error);
  try {
    o.validate("");
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("synthetic.ring_texture: only for scene: ring"), std::string::npos) << e.what();
  }
  // The corridor's and the courtyard's identity keep no ring keys; a ring's has them and reads back.
  for (const char* scene : {"corridor", "courtyard"})
    for (const char* k : {"ring_object_size", "ring_texture", "ring_spacing"})
      EXPECT_FALSE(SyntheticOptions::defaultsFor(scene).toJson().contains(k)) << scene << " " << k;
  SyntheticOptions r = SyntheticOptions::defaultsFor("ring");
  r.ring_spacing = 25;
  const nlohmann::json j = r.toJson();
  EXPECT_EQ(j.at("scene"), "ring");
  EXPECT_EQ(j.at("ring_spacing"), 25.0);
  EXPECT_EQ(SyntheticOptions::fromJson(j).toJson(), j);
}

TEST(Synthetic, SceneDefaultsAndIdentity) {
  EXPECT_EQ(SyntheticOptions::defaultsFor("courtyard").frames, 30);
  EXPECT_EQ(SyntheticOptions::defaultsFor("courtyard").width, 1920);
  EXPECT_THROW(SyntheticOptions::defaultsFor("castle"), Error);
  // The corridor's JSON has no scene key (its datasets keep their identity); a courtyard's does,
  // and reads back as a courtyard.
  EXPECT_FALSE(SyntheticOptions().toJson().contains("scene"));
  const nlohmann::json j = smallCourtyard().toJson();
  EXPECT_EQ(j.at("scene"), "courtyard");
  const SyntheticOptions back = SyntheticOptions::fromJson(j);
  EXPECT_EQ(back.scene, "courtyard");
  EXPECT_EQ(back.toJson(), j);
  // Options added since keep a default scene's identity; set, they are part of it and read back.
  for (const char* k : {"depth_offset_x", "depth_offset_y", "depth_offset_z"}) EXPECT_FALSE(SyntheticOptions().toJson().contains(k)) << k;
  SyntheticOptions off;
  off.depth_offset_y = -0.015;
  EXPECT_EQ(off.toJson().at("depth_offset_y"), -0.015);
  EXPECT_EQ(SyntheticOptions::fromJson(off.toJson()).depth_offset_y, -0.015);
  EXPECT_NE(off.toJson(), SyntheticOptions().toJson());
}

TEST(Synthetic, TexturedEnoughForFeatures) {
  SyntheticOptions o = small();
  o.width = 640;
  o.height = 480;
  o.frames = 3;
  const Dataset d = generated("synth-feat", o);
  auto orb = cv::ORB::create(3000);
  std::vector<cv::KeyPoint> kp;
  orb->detect(loadGray(d, 1), kp);
  EXPECT_GT(kp.size(), 1500u);
  // Spread over the image: every quarter has features.
  int quarters[4] = {0, 0, 0, 0};
  for (const auto& k : kp) ++quarters[(k.pt.x > 320) + 2 * (k.pt.y > 240)];
  for (int q : quarters) EXPECT_GT(q, 100);
}

TEST(Synthetic, NoiseOptionsChangeImagesButNotGroundTruth) {
  SyntheticOptions o = small();
  o.frames = 2;
  const Dataset clean = generated("synth-clean", o);
  o.image_noise = 4;
  o.depth_noise = 0.003;
  const Dataset noisy = generated("synth-noisy", o);
  const cv::Mat a = loadGray(clean, 1), b = loadGray(noisy, 1);
  cv::Mat diff;
  cv::absdiff(a, b, diff);
  EXPECT_GT(cv::mean(diff)[0], 1.0);
  EXPECT_LT(cv::mean(diff)[0], 8.0);
  EXPECT_LT((*clean.frames[1].gt - *noisy.frames[1].gt).norm(), 1e-9);
  // #45: depth noise is what it says: Gaussian, sigma depth_noise at 1 m, growing with depth
  // squared (the difference at depth z has a spread of 0.003 z^2), zero-mean; holes stay holes.
  const cv::Mat za = loadDepth(clean, 1), zb = loadDepth(noisy, 1);
  double sum = 0, sum2 = 0;
  int n = 0;
  for (int y = 0; y < za.rows; ++y)
    for (int x = 0; x < za.cols; ++x) {
      const float z = za.at<float>(y, x);
      if (!(z > 0)) {
        EXPECT_EQ(zb.at<float>(y, x), 0.0f);
        continue;
      }
      const double u = (zb.at<float>(y, x) - z) / (0.003 * z * z);  // a unit normal, if the model holds
      sum += u;
      sum2 += u * u;
      ++n;
    }
  ASSERT_GT(n, 10000);
  EXPECT_NEAR(sum / n, 0.0, 0.05);
  EXPECT_NEAR(std::sqrt(sum2 / n), 1.0, 0.1);  // (the depth files quantise to 0.2 mm, small beside the noise)
}

}  // namespace
}  // namespace bench
