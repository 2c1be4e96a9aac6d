// The Kinect depth model (datasets/synthetic/kinect_depth.h) on scenes built so each property has
// a known answer: disparity steps and noise growing with z^2, the projector's shadow beside an
// occluder (its width from the baseline), no readings at grazing angles or on dark surfaces,
// flicker only at depth edges; and the room scene that uses it (bench synth --scene room).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>

#include "datasets/images.h"
#include "datasets/loaders/registry.h"
#include "datasets/synthetic/generator.h"
#include "datasets/synthetic/kinect_depth.h"
#include "datasets/synthetic/renderer.h"
#include "datasets/synthetic/room_scene.h"
#include "src/util/error.h"
#include "tests/test_paths.h"

namespace bench {
namespace {

const Intrinsics kK{525, 525, 159.5, 119.5, 320, 240};

// A camera at the origin looking along +x (headingPose), and a wall facing it at x = `at`.
QuadScene wallAt(double at, double contrast, const Vec3& colour = Vec3(0.6, 0.6, 0.6)) {
  QuadScene s;
  std::mt19937 rng(1);
  const int m = addMaterial(s, rng, colour, contrast);
  s.quads.push_back({Vec3(at, 20, -20), Vec3(0, 0, 40), Vec3(0, -40, 0), m, false});  // normal -x, towards the camera
  return s;
}
Pose camera() { return headingPose(0, 0, 0, Vec3::Zero()); }
Pose projectorOf(const Pose& ir, const KinectModel& m) {
  Pose p = Pose::Identity();
  p(0, 3) = m.baseline_m;
  return ir * p;
}
cv::Mat measure(const QuadScene& s, const KinectModel& m, std::uint64_t seed, const Pose& ir = camera()) {
  const RenderedView v = renderView(s, kK, ir);
  return kinectDepth(v.depth, renderView(s, kK, projectorOf(ir, m)).depth, v.color, kK, m, seed);
}
std::vector<double> readings(const cv::Mat& d) {
  std::vector<double> out;
  for (int y = 20; y < d.rows - 20; ++y)
    for (int x = 20; x < d.cols - 40; ++x)
      if (d.at<float>(y, x) > 0) out.push_back(d.at<float>(y, x));
  return out;
}
double stddev(const std::vector<double>& v) {
  double m = 0, s = 0;
  for (double x : v) m += x;
  m /= static_cast<double>(v.size());
  for (double x : v) s += (x - m) * (x - m);
  return std::sqrt(s / static_cast<double>(v.size() - 1));
}

TEST(KinectDepth, DisparityStepsAndNoiseGrowWithDepthSquared) {
  const KinectModel m;
  const double bf = m.baseline_m * kK.fx;
  for (const double z : {1.0, 3.0}) {
    const std::vector<double> r = readings(measure(wallAt(z, 0.2), m, 7));
    ASSERT_GT(r.size(), 20000u);
    // Every reading is b f / (k / 8) for a whole k: the steps of a 1/8-pixel disparity.
    for (std::size_t i = 0; i < r.size(); i += 97) {
      const double k = bf / r[i] / m.disparity_step_px;
      EXPECT_NEAR(k, std::round(k), 1e-3) << r[i];
    }
    const std::set<double> levels(r.begin(), r.end());
    ASSERT_GE(levels.size(), 2u);
    const double step = *std::next(levels.begin()) - *levels.begin();
    EXPECT_NEAR(step, z * z * m.disparity_step_px / bf, 0.1 * z * z * m.disparity_step_px / bf) << "at " << z << " m";
    // The noise of z is the disparity's times z^2 / (b f), quantised.
    const double expected = std::hypot(m.disparity_sigma_px, m.disparity_step_px / std::sqrt(12.0)) * z * z / bf;
    EXPECT_NEAR(stddev(r), expected, 0.15 * expected) << "at " << z << " m";
  }
}

TEST(KinectDepth, TheProjectorsShadowLiesBesideAnOccluderAsWideAsTheBaselineMakesIt) {
  KinectModel m;
  m.disparity_sigma_px = 0;
  QuadScene s = wallAt(3.0, 0.2);
  s.quads.push_back({Vec3(1.0, 0.1, -0.3), Vec3(0, 0, 0.6), Vec3(0, -0.2, 0), 0, false});  // a board at 1 m, 20 cm wide
  const RenderedView v = renderView(s, kK, camera());
  const cv::Mat d = measure(s, m, 3);
  // Along the middle row: the board's pixels, then on one side a band with no reading.
  const int y = 120;
  int first = -1, last = -1;
  for (int x = 0; x < kK.width; ++x)
    if (std::abs(v.depth.at<float>(y, x) - 1.0f) < 0.05f) {
      if (first < 0) first = x;
      last = x;
    }
  ASSERT_GT(first, 60);
  ASSERT_LT(last, 260);
  const auto missingRun = [&](int from, int step) {
    int n = 0;
    for (int x = from; x >= 0 && x < kK.width && d.at<float>(y, x) == 0; x += step) ++n;
    return n;
  };
  const double width = m.baseline_m * kK.fx * (1 / 1.0 - 1 / 3.0);  // the disparity between the board and the wall: 26 px
  const int left = missingRun(first - 1, -1), right = missingRun(last + 1, 1);
  const int shadow = std::max(left, right), other = std::min(left, right);
  EXPECT_NEAR(shadow, width, m.edge_px + 2.0) << "left " << left << ", right " << right;
  EXPECT_LE(other, m.edge_px) << "no shadow on the projector's side";
  EXPECT_EQ(left > right, true) << "the projector is to the right (+x): the shadow falls left of the board";
}

TEST(KinectDepth, NoReadingOnDarkSurfacesOrAtGrazingAngles) {
  const KinectModel m;
  const auto valid = [](const cv::Mat& d, int x0, int x1) {
    int n = 0, all = 0;
    for (int y = 30; y < 210; ++y)
      for (int x = x0; x < x1; ++x, ++all) n += d.at<float>(y, x) > 0;
    return static_cast<double>(n) / all;
  };
  EXPECT_GT(valid(measure(wallAt(2.0, 0.2), m, 1), 40, 280), 0.98);
  EXPECT_LT(valid(measure(wallAt(2.0, 0.2, Vec3(0.03, 0.03, 0.03)), m, 1), 40, 280), 0.02) << "a dark wall returns too little light";
  // A wall nearly along the view (15 deg off the optical axis): the rays meet it from 58 deg (the image's side
  // towards it) to 90 deg from its normal, 0.6 m from the camera at its nearest. Beyond 82 deg
  // nothing comes back; below 65 deg nearly all.
  QuadScene turned;
  std::mt19937 rng(1);
  const int mat = addMaterial(turned, rng, Vec3(0.6, 0.6, 0.6), 0.2);
  const Vec3 along = Vec3(std::sin(75 * M_PI / 180), -std::cos(75 * M_PI / 180), 0);
  turned.quads.push_back({Vec3(2.3, 0, -5) - 20 * along, Vec3(0, 0, 10), 40 * along, mat, false});
  const Vec3 normal = turned.quads[0].normal();
  const Pose cam = camera();
  const RenderedView v = renderView(turned, kK, cam);
  const cv::Mat d = measure(turned, m, 1);
  int grazing = 0, grazing_read = 0, steep = 0, steep_read = 0;
  for (int y = 30; y < 210; ++y)
    for (int x = 60; x < 300; ++x) {  // right of the band on the left that the projector does not light
      const double z = v.depth.at<float>(y, x);
      if (!(z > m.min_range_m + 0.2 && z < m.max_range_m - 0.5)) continue;  // well within the range
      const Vec3 ray = cam.block<3, 3>(0, 0) * Vec3((x - kK.cx) / kK.fx, (y - kK.cy) / kK.fy, 1).normalized();
      const double deg = std::acos(std::abs(ray.dot(normal))) * 180 / M_PI;
      if (deg > m.grazing_end_deg) grazing_read += d.at<float>(y, x) > 0, ++grazing;
      if (deg < 65) steep_read += d.at<float>(y, x) > 0, ++steep;
    }
  ASSERT_GT(grazing, 1000);
  ASSERT_GT(steep, 1000);
  EXPECT_EQ(grazing_read, 0);
  EXPECT_GT(steep_read, 0.9 * steep);
}

TEST(KinectDepth, ReadingsFlickerFromFrameToFrameOnlyAtDepthEdges) {
  KinectModel m;
  m.disparity_sigma_px = 0;  // without noise, two frames differ only where the model draws at random
  QuadScene s = wallAt(3.0, 0.2);
  s.quads.push_back({Vec3(2.0, 0.3, -0.4), Vec3(0, 0, 0.8), Vec3(0, -0.6, 0), 0, false});
  const RenderedView v = renderView(s, kK, camera());
  const cv::Mat a = measure(s, m, 1), b = measure(s, m, 2);
  int differ = 0, far_from_edge = 0;
  for (int y = 0; y < kK.height; ++y)
    for (int x = 0; x < kK.width; ++x) {
      if (a.at<float>(y, x) == b.at<float>(y, x)) continue;
      ++differ;
      bool near = false;
      for (int dy = -m.edge_px; dy <= m.edge_px; ++dy)
        for (int dx = -m.edge_px; dx <= m.edge_px; ++dx) {
          const int xx = std::clamp(x + dx, 0, kK.width - 1), yy = std::clamp(y + dy, 0, kK.height - 1);
          near = near || std::abs(v.depth.at<float>(yy, xx) - v.depth.at<float>(y, x)) > 0.05f * v.depth.at<float>(y, x);
        }
      far_from_edge += !near;
    }
  EXPECT_GT(differ, 100) << "the edges flicker";
  EXPECT_EQ(far_from_edge, 0);
}

TEST(KinectDepth, TheRoomIsWalkedAroundTwiceWithKinectDepth) {
  SyntheticOptions o = SyntheticOptions::defaultsFor("room");
  EXPECT_EQ(o.depth_model, "kinect");
  EXPECT_EQ(o.frames, 600);
  o.frames = 20;
  o.fps = 1;  // 20 s: the two loops in 20 frames
  o.width = 160;
  o.height = 120;
  DatasetSpec spec;
  spec.name = "room";
  spec.type = "synthetic";
  spec.path = scratchDir("kinect-room");
  spec.synthetic = o;
  generateSynthetic(spec.path, o);
  const Dataset d = loadDataset(spec);
  ASSERT_EQ(d.ground_truth.size(), 20u);
  // A loop: frame 10 stands where frame 0 stood (within the hand's shake), frame 5 across the room.
  EXPECT_LT((d.ground_truth.position(10) - d.ground_truth.position(0)).norm(), 0.03);
  EXPECT_GT((d.ground_truth.position(5) - d.ground_truth.position(0)).norm(), 2.5);
  // Kinect depth: holes (shadows, the dark sofa and screen, range), the rest on 1/8-pixel steps.
  const double bf = KinectModel().baseline_m * d.K.fx;
  int valid = 0, all = 0, off_step = 0;
  for (std::size_t i = 0; i < d.frames.size(); ++i) {
    const cv::Mat z = loadDepth(d, i);
    for (int y = 0; y < z.rows; ++y)
      for (int x = 0; x < z.cols; ++x, ++all) {
        const double v = z.at<float>(y, x);
        if (!(v > 0)) continue;
        ++valid;
        const double k = bf / v / 0.125;  // 1/8 pixels of disparity: whole, but for the file's 0.2 mm units
        off_step += std::abs(k - std::round(k)) > 0.05;
      }
  }
  EXPECT_GT(valid, 0.6 * all);
  EXPECT_LT(valid, 0.97 * all);
  EXPECT_LT(off_step, valid / 50);
  // synthetic.json says how the depth was made; another model is another dataset.
  SyntheticOptions g = o;
  g.depth_model = "gaussian";
  EXPECT_NE(g.toJson(), o.toJson());
  EXPECT_FALSE(SyntheticOptions().toJson().contains("depth_model")) << "the corridor's identity is unchanged";
  g.depth_model = "kinect";
  g.depth_noise = 0.01;
  EXPECT_THROW(g.validate(""), Error);
}

}  // namespace
}  // namespace bench
