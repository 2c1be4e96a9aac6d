// The synthetic corridor: deterministic, geometrically consistent (depth, poses and mesh agree),
// textured enough for feature detectors, and loadable as a TUM dataset.
#include <gtest/gtest.h>

#include <filesystem>
#include <opencv2/features2d.hpp>
#include <opencv2/imgproc.hpp>

#include "datasets/loaders/registry.h"
#include "datasets/synthetic/corridor_scene.h"
#include "datasets/synthetic/generator.h"
#include "src/io/ply.h"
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

TEST(Synthetic, DepthPosesAndMeshAgree) {
  const Dataset d = generated("synth-geo", small());
  EXPECT_DOUBLE_EQ(d.depth_scale, 1.0 / 5000.0);
  ASSERT_FALSE(d.reference_mesh.empty());
  ASSERT_FALSE(d.model.empty());
  const TriangleMesh mesh = readPlyMesh(d.reference_mesh);
  ASSERT_GT(mesh.triangles.size(), 20u);
  // Planes of the mesh triangles.
  std::vector<std::pair<Vec3, double>> planes;
  for (const auto& t : mesh.triangles) {
    const Vec3 a = mesh.vertices[t[0]], b = mesh.vertices[t[1]], c = mesh.vertices[t[2]];
    const Vec3 n = (b - a).cross(c - a).normalized();
    planes.emplace_back(n, n.dot(a));
  }
  const cv::Mat depth0 = loadDepth(d, 0), depth5 = loadDepth(d, 5);
  const Pose T0 = *d.frames[0].gt, T5 = *d.frames[5].gt;
  int checked = 0, consistent = 0;
  for (int y = 5; y < depth0.rows; y += 11)
    for (int x = 5; x < depth0.cols; x += 11) {
      const double z = depth0.at<float>(y, x);
      ASSERT_GT(z, 0.0);
      const Vec3 pc((x - d.K.cx) / d.K.fx * z, (y - d.K.cy) / d.K.fy * z, z);
      const Vec3 pw = T0.block<3, 3>(0, 0) * pc + T0.block<3, 1>(0, 3);
      double best = 1e9;
      for (const auto& [n, off] : planes) best = std::min(best, std::abs(n.dot(pw) - off));
      EXPECT_LT(best, 2e-3) << "pixel " << x << "," << y << " lies off the mesh";
      // Seen again from frame 5 where not occluded: the same depth there.
      const Vec3 q = inverseRigid(T5).block<3, 3>(0, 0) * pw + inverseRigid(T5).block<3, 1>(0, 3);
      if (q.z() <= 0.1) continue;
      const int u = static_cast<int>(std::lround(d.K.fx * q.x() / q.z() + d.K.cx));
      const int v = static_cast<int>(std::lround(d.K.fy * q.y() / q.z() + d.K.cy));
      if (u < 0 || v < 0 || u >= depth5.cols || v >= depth5.rows) continue;
      ++checked;
      if (std::abs(depth5.at<float>(v, u) - q.z()) < 0.02 * q.z()) ++consistent;
    }
  ASSERT_GT(checked, 50);
  EXPECT_GT(consistent, 0.9 * checked);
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
}

}  // namespace
}  // namespace bench
