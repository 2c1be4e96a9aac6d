// In-house SURF: keypoints found again under known rotation, scale and brightness changes, and
// descriptors that match them, on a real photo (a Strecha image when ../shared is present, else a
// frame of the synthetic corridor).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <random>
#include <set>
#include <opencv2/features2d.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "datasets/images.h"
#include "datasets/synthetic/generator.h"
#include "datasets/loaders/registry.h"
#include "src/features/guided_matching.h"
#include "src/features/matching.h"
#include "src/features/surf.h"
#include "src/sfm/two_view.h"
#include "src/core/two_nearest.h"
#include "tests/test_data.h"
#include "tests/test_paths.h"

namespace bench {
namespace {

cv::Mat testImage(std::string& source) {
  const std::string strecha = sharedDir() + "/datasets/strecha/fountain-P11/images/0005.jpg";
  cv::Mat img;
  if (std::filesystem::exists(strecha)) {
    img = cv::imread(strecha, cv::IMREAD_GRAYSCALE);
    cv::resize(img, img, cv::Size(768, 512), 0, 0, cv::INTER_AREA);
    source = "Strecha fountain-P11/0005.jpg at 768x512";
  } else {
    const std::string d = scratchDir("surf-img");
    SyntheticOptions o;
    o.frames = 2;
    generateSynthetic(d, o);
    img = cv::imread(d + "/rgb/1000.000000.png", cv::IMREAD_GRAYSCALE);
    source = "synthetic corridor frame (../shared absent)";
  }
  return img;
}

struct Score {
  double repeatability = 0, matching = 0;
  int n = 0;
};

// Keypoints of `a` that land inside `b` under the affine map A; repeated when a keypoint of `b`
// lies within 2.5 px (of the scaled size) with a consistent scale; matched when the descriptor's
// nearest neighbour (ratio 0.8) is such a keypoint.
Score score(const SurfFeatures& fa, const SurfFeatures& fb, const cv::Matx23d& A, double scale, cv::Size size_b) {
  Score s;
  int inside = 0, repeated = 0, correct = 0;
  cv::BFMatcher bf(cv::NORM_L2);
  std::vector<std::vector<cv::DMatch>> knn;
  bf.knnMatch(fa.descriptors, fb.descriptors, knn, 2);
  for (std::size_t i = 0; i < fa.keypoints.size(); ++i) {
    const SurfKeypoint& k = fa.keypoints[i];
    const cv::Vec3d p(k.x, k.y, 1.0);
    const cv::Vec2d q = A * p;
    if (q[0] < 20 || q[1] < 20 || q[0] > size_b.width - 20 || q[1] > size_b.height - 20) continue;
    ++inside;
    auto same = [&](const SurfKeypoint& m) {
      const double tol = std::max(2.5, 0.5 * k.scale * scale);
      const double ratio = m.scale / (k.scale * scale);
      return std::hypot(m.x - q[0], m.y - q[1]) < tol && ratio > 0.7 && ratio < 1.4;
    };
    for (const SurfKeypoint& m : fb.keypoints)
      if (same(m)) {
        ++repeated;
        break;
      }
    if (knn[i].size() == 2 && knn[i][0].distance < 0.8 * knn[i][1].distance && same(fb.keypoints[static_cast<std::size_t>(knn[i][0].trainIdx)]))
      ++correct;
  }
  s.n = inside;
  s.repeatability = inside ? static_cast<double>(repeated) / inside : 0;
  s.matching = inside ? static_cast<double>(correct) / inside : 0;
  return s;
}

class SurfWarp : public ::testing::Test {
 protected:
  void SetUp() override {
    img = testImage(source);
    opts.max_keypoints = 1500;
    opts.hessian_threshold = 10;
    base = detectSurf(img, opts);
  }
  cv::Mat img;
  std::string source;
  SurfOptions opts;
  SurfFeatures base;
};

TEST_F(SurfWarp, RotationThirtyDegrees) {
  const cv::Point2f c(img.cols / 2.0f, img.rows / 2.0f);
  const cv::Mat R = cv::getRotationMatrix2D(c, 30.0, 1.0);
  cv::Mat warped;
  cv::warpAffine(img, warped, R, img.size(), cv::INTER_LINEAR);
  const Score s = score(base, detectSurf(warped, opts), cv::Matx23d(R), 1.0, img.size());
  RecordProperty("source", source);
  std::printf("rotation 30 deg on %s: %d keypoints, repeatability %.3f, matching %.3f\n", source.c_str(), s.n, s.repeatability, s.matching);
  EXPECT_GT(s.n, 300);
  EXPECT_GT(s.repeatability, 0.55);  // measured 0.62 on the Strecha photo
  EXPECT_GT(s.matching, 0.28);       // measured 0.33
}

TEST_F(SurfWarp, ScaleSeventyPercent) {
  const cv::Matx23d S(0.7, 0, 0, 0, 0.7, 0);
  cv::Mat warped;
  cv::resize(img, warped, cv::Size(), 0.7, 0.7, cv::INTER_AREA);
  const Score s = score(base, detectSurf(warped, opts), S, 0.7, warped.size());
  std::printf("scale 0.7 on %s: %d keypoints, repeatability %.3f, matching %.3f\n", source.c_str(), s.n, s.repeatability, s.matching);
  EXPECT_GT(s.repeatability, 0.45);  // measured 0.51
  EXPECT_GT(s.matching, 0.30);       // measured 0.36
}

TEST_F(SurfWarp, BrightnessAndContrast) {
  cv::Mat changed;
  img.convertTo(changed, -1, 0.7, 40);  // contrast 0.7, brightness +40
  // det(H) scales with the square of the contrast: compare at the same relative threshold.
  SurfOptions o = opts;
  o.hessian_threshold = opts.hessian_threshold * 0.7 * 0.7;
  const Score s = score(base, detectSurf(changed, o), cv::Matx23d(1, 0, 0, 0, 1, 0), 1.0, img.size());
  std::printf("brightness on %s: %d keypoints, repeatability %.3f, matching %.3f\n", source.c_str(), s.n, s.repeatability, s.matching);
  EXPECT_GT(s.repeatability, 0.9);  // measured 0.98
  EXPECT_GT(s.matching, 0.85);      // measured 0.95
}

TEST_F(SurfWarp, DescriptorsAreUnitLengthWithLaplacianSign) {
  ASSERT_GT(base.keypoints.size(), 500u);
  EXPECT_LE(base.keypoints.size(), 1500u);
  EXPECT_EQ(base.descriptors.cols, 64);
  for (int i = 0; i < base.descriptors.rows; i += 37) EXPECT_NEAR(cv::norm(base.descriptors.row(i)), 1.0, 1e-5);
  int pos = 0, neg = 0;
  for (const auto& k : base.keypoints) (k.laplacian > 0 ? pos : neg)++;
  EXPECT_EQ(pos + neg, static_cast<int>(base.keypoints.size()));
  EXPECT_GT(pos, 0);
  EXPECT_GT(neg, 0);
  SurfOptions e = opts;
  e.extended = true;
  e.upright = true;
  const SurfFeatures x = detectSurf(img, e);
  EXPECT_EQ(x.descriptors.cols, 128);
  for (const auto& k : x.keypoints) EXPECT_EQ(k.angle, 0.0f);
}

TEST_F(SurfWarp, CapSpreadsKeypointsOverTheImage) {
  SurfOptions o = opts;
  o.max_keypoints = 200;
  const SurfFeatures f = detectSurf(img, o);
  EXPECT_EQ(f.keypoints.size(), 200u);
  int cells[4] = {0, 0, 0, 0};
  for (const auto& k : f.keypoints) ++cells[(k.x > img.cols / 2) + 2 * (k.y > img.rows / 2)];
  for (int c : cells) EXPECT_GT(c, 20);
}

TEST_F(SurfWarp, CapKeepsTheLargestWhenAsked) {
  SurfOptions all = opts;
  all.max_keypoints = 0;
  std::vector<SurfKeypoint> every = detectSurf(img, all).keypoints;
  ASSERT_GT(every.size(), 400u);
  std::sort(every.begin(), every.end(), [](const SurfKeypoint& a, const SurfKeypoint& b) { return a.scale > b.scale; });
  SurfOptions o = opts;
  o.max_keypoints = 200;
  o.keep = "largest";
  const SurfFeatures f = detectSurf(img, o);
  ASSERT_EQ(f.keypoints.size(), 200u);
  ASSERT_EQ(f.descriptors.rows, 200);
  // Exactly the 200 largest scales of all keypoints (equal scales at the boundary: either).
  std::vector<float> kept;
  for (const SurfKeypoint& k : f.keypoints) kept.push_back(k.scale);
  std::sort(kept.rbegin(), kept.rend());
  for (std::size_t i = 0; i < kept.size(); ++i) EXPECT_EQ(kept[i], every[i].scale) << i;
  EXPECT_GT(kept.back(), every.back().scale);  // the cap left out small ones
  o.keep = "biggest";
  EXPECT_THROW(o.validate(), std::invalid_argument);
}

TEST(Surf, BlobIsFoundAtItsScaleAndCentre) {
  // A dark Gaussian blob on a bright background: one keypoint at its centre, laplacian +1
  // (trace of the Hessian positive at a dark blob), scale near the blob's sigma.
  cv::Mat img(200, 200, CV_8UC1, cv::Scalar(200));
  for (int y = 0; y < 200; ++y)
    for (int x = 0; x < 200; ++x) {
      const double r2 = (x - 100.3) * (x - 100.3) + (y - 90.6) * (y - 90.6);
      img.at<uchar>(y, x) = static_cast<uchar>(200 - 150 * std::exp(-r2 / (2 * 6.0 * 6.0)));
    }
  SurfOptions o;
  o.hessian_threshold = 50;
  const SurfFeatures f = detectSurf(img, o);
  ASSERT_FALSE(f.keypoints.empty());
  const auto best =
      *std::max_element(f.keypoints.begin(), f.keypoints.end(), [](const SurfKeypoint& a, const SurfKeypoint& b) { return a.response < b.response; });
  EXPECT_NEAR(best.x, 100.3, 0.6);
  EXPECT_NEAR(best.y, 90.6, 0.6);
  EXPECT_EQ(best.laplacian, 1);
  EXPECT_GT(best.scale, 6.0 / 1.6);
  EXPECT_LT(best.scale, 6.0 * 1.6);
}

// upsample: the same blobs found on the doubled image are given in the image's own pixels and
// scales (the doubled image's centres are not the image's: x = x2 / 2 - 1/4), and blobs below
// the smallest scale the filters sample are found only that way.
TEST(Surf, UpsampledDetectionKeepsTheImagesCoordinatesAndFindsSmallerBlobs) {
  auto blobs = [](double sigma) {
    cv::Mat img(240, 240, CV_8UC1, cv::Scalar(200));
    for (int y = 0; y < 240; ++y)
      for (int x = 0; x < 240; ++x) {
        double v = 200;
        for (const auto& [cx, cy] : {std::pair<double, double>{60.3, 70.6}, {170.8, 150.2}})
          v -= 150 * std::exp(-((x - cx) * (x - cx) + (y - cy) * (y - cy)) / (2 * sigma * sigma));
        img.at<uchar>(y, x) = static_cast<uchar>(std::lround(v));
      }
    return img;
  };
  auto strongest = [](const SurfFeatures& f, double cx, double cy) {
    const SurfKeypoint* best = nullptr;
    for (const SurfKeypoint& k : f.keypoints)
      if (std::hypot(k.x - cx, k.y - cy) < 3 && (!best || k.response > best->response)) best = &k;
    return best;
  };
  SurfOptions o;
  o.hessian_threshold = 50;
  SurfOptions up = o;
  up.upsample = "on";
  const cv::Mat big = blobs(5.0);
  const SurfFeatures a = detectSurf(big, o), b = detectSurf(big, up);
  for (const auto& [cx, cy] : {std::pair<double, double>{60.3, 70.6}, {170.8, 150.2}}) {
    const SurfKeypoint *ka = strongest(a, cx, cy), *kb = strongest(b, cx, cy);
    ASSERT_TRUE(ka && kb) << cx;
    // Measured: within 0.015 px of the centre (60.294, 70.587 for 60.3, 70.6); a doubled image's
    // coordinates taken as the image's without the quarter-pixel shift would be 0.25 px off.
    EXPECT_NEAR(kb->x, cx, 0.08) << "upsampled, in the image's pixels";
    EXPECT_NEAR(kb->y, cy, 0.08);
    EXPECT_NEAR(kb->scale / ka->scale, 1.0, 0.25) << "the same blob at the same scale";
    EXPECT_EQ(kb->laplacian, ka->laplacian);
  }
  // Blobs of sigma 1.1 px: below the smallest scale searched for maxima (the first octave's second
  // filter, sigma 2), found on the doubled image.
  const cv::Mat small = blobs(1.1);
  EXPECT_FALSE(strongest(detectSurf(small, o), 60.3, 70.6)) << "not found without upsampling";
  // auto: doubled when the image at its own size gives fewer keypoints than the cap (two blobs
  // here), at its own size when it fills the cap.
  SurfOptions aut = o;
  aut.upsample = "auto";
  aut.max_keypoints = 1000;
  EXPECT_EQ(detectSurf(small, aut).keypoints.size(), detectSurf(small, up).keypoints.size());
  EXPECT_GT(detectSurf(small, aut).keypoints.size(), 0u) << "none at its own size: doubled";
  SurfOptions off = o;
  off.max_keypoints = aut.max_keypoints = static_cast<int>(a.keypoints.size());  // the large blobs fill exactly this cap at 1x
  const SurfFeatures fa = detectSurf(big, aut), fo = detectSurf(big, off);
  ASSERT_EQ(fa.keypoints.size(), fo.keypoints.size());
  for (std::size_t k = 0; k < fa.keypoints.size(); ++k) EXPECT_EQ(fa.keypoints[k].x, fo.keypoints[k].x) << "filled at its own size: not doubled";
  const SurfFeatures fs = detectSurf(small, up);
  const SurfKeypoint* ks = strongest(fs, 60.3, 70.6);
  ASSERT_TRUE(ks);
  EXPECT_LT(ks->scale, 2.0);
  EXPECT_NEAR(ks->x, 60.3, 0.1);
}

TEST(Surf, RefinedLocationOfLargeBlobs) {
  // Large blobs are found at coarse octaves (sampling step 2-4 px): re-fitting at the neighbouring
  // sample while the offset exceeds half a sample keeps their centres within a fraction of a step.
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> frac(0.0, 1.0);
  double err[2] = {0, 0};
  int found[2] = {0, 0};
  for (int trial = 0; trial < 24; ++trial) {
    const double cx = 150 + 4 * frac(rng), cy = 140 + 4 * frac(rng), sigma = 10 + 6 * frac(rng);
    cv::Mat img(300, 300, CV_8UC1, cv::Scalar(210));
    for (int y = 0; y < 300; ++y)
      for (int x = 0; x < 300; ++x)
        img.at<uchar>(y, x) = static_cast<uchar>(210 - 160 * std::exp(-((x - cx) * (x - cx) + (y - cy) * (y - cy)) / (2 * sigma * sigma)));
    for (int refine = 0; refine < 2; ++refine) {
      SurfOptions o;
      o.hessian_threshold = 20;
      o.refine_location = refine == 1;
      const SurfFeatures f = detectSurf(img, o);
      if (f.keypoints.empty()) continue;
      const auto best = *std::max_element(f.keypoints.begin(), f.keypoints.end(),
                                          [](const SurfKeypoint& a, const SurfKeypoint& b) { return a.response < b.response; });
      err[refine] += std::hypot(best.x - cx, best.y - cy);
      ++found[refine];
    }
  }
  EXPECT_GE(found[1], 20);
  ASSERT_GT(found[0], 0);
  const double legacy = err[0] / found[0], refined = err[1] / found[1];
  std::printf("large blobs: mean centre error %.3f px refined (%d of 24 found), %.3f px with one fit (%d)\n", refined, found[1], legacy, found[0]);
  // Measured: 0.051 px refined, 0.105 px with one fit (the images and the seed are fixed). A
  // refinement that did nothing would leave the one-fit error; no sub-sample fit at all, ~1 px.
  EXPECT_LT(refined, 0.08);
  EXPECT_LT(refined, 0.7 * legacy);
  EXPECT_LT(legacy, 0.2);
}

TEST(Surf, RejectsBadInput) {
  SurfOptions o;
  EXPECT_THROW(detectSurf(cv::Mat(), o), std::invalid_argument);
  EXPECT_THROW(detectSurf(cv::Mat(10, 10, CV_32F), o), std::invalid_argument);
  o.octaves = 0;
  EXPECT_THROW(o.validate(), std::invalid_argument);
}

// Guided matching (#42) on two views of the synthetic ring 22.5 degrees apart, with the pair's
// true epipolar geometry: every match lies near its epipolar lines in both images, no keypoint is
// used twice, and it finds more true matches than the whole-image ratio test with no larger
// share of wrong ones; with a wrong geometry it finds next to none.
TEST(Matching, GuidedMatchingFindsTheTrueMatchesAlongTheEpipolarLines) {
  SyntheticOptions so = SyntheticOptions::defaultsFor("ring");
  so.frames = 16;
  const std::string dir = scratchDir("surf-guided");
  generateSynthetic(dir, so);
  const Dataset d = loadFolder("tum", dir, "ring");
  SurfOptions o;
  o.hessian_threshold = 10;
  o.max_keypoints = 4000;
  const SurfFeatures fa = detectSurf(loadGray(d, 0), o), fb = detectSurf(loadGray(d, 1), o);
  std::vector<Eigen::Vector2d> pa, pb;
  for (const SurfKeypoint& k : fa.keypoints) pa.emplace_back(k.x, k.y);
  for (const SurfKeypoint& k : fb.keypoints) pb.emplace_back(k.x, k.y);
  // The true geometry: b_from_a = inverse(world_from_b) * world_from_a; F = K^-T [t]x R K^-1.
  const Pose ba = inverseRigid(*d.frames[1].gt) * *d.frames[0].gt;
  const Mat3 R = ba.block<3, 3>(0, 0);
  const Vec3 t = ba.block<3, 1>(0, 3);
  Mat3 tx, Ki;
  tx << 0, -t.z(), t.y(), t.z(), 0, -t.x(), -t.y(), t.x(), 0;
  Ki << 1 / d.K.fx, 0, -d.K.cx / d.K.fx, 0, 1 / d.K.fy, -d.K.cy / d.K.fy, 0, 0, 1;
  const Mat3 F = Ki.transpose() * tx * R * Ki;
  const cv::Mat depth = loadDepth(d, 0);
  // Correct: keypoint a's surface point, seen from b, within 3 px of keypoint b.
  auto correct = [&](const FeatureMatch& m) {
    const Eigen::Vector2d& x = pa[static_cast<std::size_t>(m.a)];
    const float z = depth.at<float>(static_cast<int>(std::lround(x.y())), static_cast<int>(std::lround(x.x())));
    if (!(z > 0)) return false;
    const Vec3 q = R * Vec3((x.x() - d.K.cx) / d.K.fx * z, (x.y() - d.K.cy) / d.K.fy * z, z) + t;
    return (Eigen::Vector2d(d.K.fx * q.x() / q.z() + d.K.cx, d.K.fy * q.y() / q.z() + d.K.cy) - pb[static_cast<std::size_t>(m.b)]).norm() < 3;
  };
  MatchOptions mo;
  const FeatureIndex ia(fa, mo), ib(fb, mo);
  const std::vector<FeatureMatch> plain = matchFeatures(fa, ia, fb, ib, mo);
  const std::vector<FeatureMatch> guided = guidedMatches(fa, pa, fb, pb, F, 3.0, mo);
  auto tally = [&](const std::vector<FeatureMatch>& ms) {
    int ok = 0;
    for (const FeatureMatch& m : ms) ok += correct(m);
    return ok;
  };
  const int plain_ok = tally(plain), guided_ok = tally(guided);
  std::printf("ring pair 0-1: plain %zu matches, %d true; guided %zu, %d true\n", plain.size(), plain_ok, guided.size(), guided_ok);
  EXPECT_GT(guided_ok, 1.5 * plain_ok);
  EXPECT_GE(static_cast<double>(guided_ok) / guided.size(), static_cast<double>(plain_ok) / plain.size());
  std::set<int> used_a, used_b;
  for (const FeatureMatch& m : guided) {
    EXPECT_TRUE(used_a.insert(m.a).second && used_b.insert(m.b).second) << "one match per keypoint";
    const Eigen::Vector3d xa(pa[static_cast<std::size_t>(m.a)].x(), pa[static_cast<std::size_t>(m.a)].y(), 1),
        xb(pb[static_cast<std::size_t>(m.b)].x(), pb[static_cast<std::size_t>(m.b)].y(), 1);
    const Eigen::Vector3d lb = F * xa, la = F.transpose() * xb;
    EXPECT_LE(std::abs(lb.dot(xb)) / std::hypot(lb.x(), lb.y()), 3.0 + 1e-9);
    EXPECT_LE(std::abs(la.dot(xa)) / std::hypot(la.x(), la.y()), 3.0 + 1e-9);
    EXPECT_EQ(fa.keypoints[static_cast<std::size_t>(m.a)].laplacian, fb.keypoints[static_cast<std::size_t>(m.b)].laplacian);
  }
  // The geometry of another pair (a quarter turn away): the lines miss the true matches.
  const Pose far = inverseRigid(*d.frames[4].gt) * *d.frames[0].gt;
  Mat3 tf;
  const Vec3 t4 = far.block<3, 1>(0, 3);
  tf << 0, -t4.z(), t4.y(), t4.z(), 0, -t4.x(), -t4.y(), t4.x(), 0;
  const std::vector<FeatureMatch> wrong = guidedMatches(fa, pa, fb, pb, Ki.transpose() * tf * Mat3(far.block<3, 3>(0, 0)) * Ki, 3.0, mo);
  EXPECT_LT(tally(wrong), guided_ok / 10);

  // A quarter turn apart the views share next to nothing: the whole-image matches verified as the
  // pipeline does (five-point MSAC, 4 px) hold fewer wrong inliers than a pair needs (15), on
  // every such pair of the ring. (When the faces of one material turned a quarter apart showed
  // one window of its texture, such pairs verified with up to 64 wrong inliers: a consistent but
  // false geometry that tied views on opposite sides of the object.)
  SurfOptions po;  // the pipeline's keypoints
  po.max_keypoints = 12000;
  po.octaves = 3;
  po.upsample = "on";
  MatchOptions pm;
  pm.ratio = 0.8;
  pm.mutual = true;
  std::vector<SurfFeatures> all;
  for (std::size_t i = 0; i < d.frames.size(); ++i) all.push_back(detectSurf(loadGray(d, i), po));
  int worst = 0;
  for (std::size_t i = 0; i < d.frames.size(); ++i) {
    const std::size_t j = (i + 4) % d.frames.size();
    const FeatureIndex ii(all[i], pm), ij(all[j], pm);
    std::vector<cv::Point2f> qa, qb;
    for (const FeatureMatch& m : matchFeatures(all[i], ii, all[j], ij, pm)) {
      qa.emplace_back(all[i].keypoints[static_cast<std::size_t>(m.a)].x, all[i].keypoints[static_cast<std::size_t>(m.a)].y);
      qb.emplace_back(all[j].keypoints[static_cast<std::size_t>(m.b)].x, all[j].keypoints[static_cast<std::size_t>(m.b)].y);
    }
    const Pose q = inverseRigid(*d.frames[j].gt) * *d.frames[i].gt;
    const Vec3 tq = q.block<3, 1>(0, 3);
    Mat3 txq;
    txq << 0, -tq.z(), tq.y(), tq.z(), 0, -tq.x(), -tq.y(), tq.x(), 0;
    const Mat3 Fq = Ki.transpose() * txq * Mat3(q.block<3, 3>(0, 0)) * Ki;
    const TwoViewResult quarter = verifyTwoView(qa, qb, d.K, 4.0, 1, false);
    int false_inliers = 0;
    for (int idx : quarter.inliers) {
      const Eigen::Vector3d xa(qa[static_cast<std::size_t>(idx)].x, qa[static_cast<std::size_t>(idx)].y, 1),
          xb(qb[static_cast<std::size_t>(idx)].x, qb[static_cast<std::size_t>(idx)].y, 1);
      const Eigen::Vector3d l = Fq * xa;
      false_inliers += std::abs(l.dot(xb)) / std::hypot(l.x(), l.y()) > 4.0;
    }
    std::printf("ring pair %zu-%zu: %zu matches, %zu verified, %d of them false\n", i, j, qa.size(), quarter.inliers.size(), false_inliers);
    worst = std::max(worst, false_inliers);
  }
  EXPECT_LT(worst, 15);
}

}  // namespace
}  // namespace bench

namespace {
// Random unit descriptors with random Laplacian signs; the second set holds noisy copies of
// some of the first, so there are true matches, ambiguous ones and none.
bench::SurfFeatures randomFeatures(int n, int dim, std::mt19937& rng, const bench::SurfFeatures* copy_of = nullptr) {
  bench::SurfFeatures f;
  f.descriptors.create(n, dim, CV_32F);
  std::normal_distribution<float> N(0, 1);
  std::uniform_int_distribution<int> sign(0, 1);
  for (int i = 0; i < n; ++i) {
    bench::SurfKeypoint k;
    k.laplacian = sign(rng) ? 1 : -1;
    cv::Mat row = f.descriptors.row(i);
    if (copy_of && i % 3 != 2 && i < copy_of->descriptors.rows) {
      k.laplacian = copy_of->keypoints[static_cast<std::size_t>(i)].laplacian;
      for (int d = 0; d < dim; ++d) row.at<float>(d) = copy_of->descriptors.at<float>(i, d) + 0.15f * N(rng) / std::sqrt(static_cast<float>(dim));
    } else {
      for (int d = 0; d < dim; ++d) row.at<float>(d) = N(rng);
    }
    cv::normalize(row, row);
    f.keypoints.push_back(k);
  }
  return f;
}
}  // namespace

// The brute-force matcher computes each pair's distance once, in a table per Laplacian sign:
// its matches must be exactly those of the ratio test, the mutual check and the gating written
// out pair by pair in double precision.
TEST(Matching, BruteForceMatchesAreTheExactRatioMutualAndGatedMatches) {
  std::mt19937 rng(7);
  for (int dim : {64, 128, 12}) {
    const bench::SurfFeatures a = randomFeatures(300, dim, rng);
    const bench::SurfFeatures b = randomFeatures(280, dim, rng, &a);
    for (bool mutual : {true, false})
      for (bool gating : {true, false}) {
        bench::MatchOptions o;
        o.brute_force = true;
        o.mutual = mutual;
        o.laplacian_gating = gating;
        o.ratio = 0.8;
        const bench::FeatureIndex ia(a, o), ib(b, o);
        const std::vector<bench::FeatureMatch> got = bench::matchFeatures(a, ia, b, ib, o);
        auto dist = [&](int i, int j) { return cv::norm(a.descriptors.row(i), b.descriptors.row(j), cv::NORM_L2); };
        auto same = [&](int i, int j) {
          return !gating || a.keypoints[static_cast<std::size_t>(i)].laplacian == b.keypoints[static_cast<std::size_t>(j)].laplacian;
        };
        std::vector<std::pair<int, int>> want;
        for (int i = 0; i < a.descriptors.rows; ++i) {
          bench::TwoNearest two;
          for (int j = 0; j < b.descriptors.rows; ++j)
            if (same(i, j)) two.offer(dist(i, j), j);
          const int j0 = two.index;
          if (j0 < 0 || two.second == std::numeric_limits<double>::infinity() || two.nearest >= o.ratio * two.second) continue;
          if (mutual) {
            int back = -1;
            double bd = 1e9;
            for (int k = 0; k < a.descriptors.rows; ++k)
              if (same(k, j0) && dist(k, j0) < bd) {
                bd = dist(k, j0);
                back = k;
              }
            if (back != i) continue;
          }
          want.emplace_back(i, j0);
        }
        ASSERT_GT(want.size(), 50u) << "dim " << dim;
        ASSERT_EQ(got.size(), want.size()) << "dim " << dim << " mutual " << mutual << " gating " << gating;
        for (std::size_t k = 0; k < got.size(); ++k) {
          EXPECT_EQ(got[k].a, want[k].first);
          EXPECT_EQ(got[k].b, want[k].second);
          EXPECT_NEAR(got[k].distance, dist(got[k].a, got[k].b), 1e-5);
        }
      }
  }
}

// The kd-tree matcher searches each Laplacian sign's features of one image in one call (and the
// ratio test's survivors back in another): its matches must be exactly those of searching every
// feature alone with knn2, forward and back, in the same indices — also where one image has a
// single feature of a sign (no index of its own) and with the gating off.
TEST(Matching, KdTreeMatchesAreThoseOfOneSearchPerFeature) {
  std::mt19937 rng(11);
  int mutual_rejects = 0;
  for (int lone : {0, 1}) {
    bench::SurfFeatures a = randomFeatures(400, 64, rng);
    const bench::SurfFeatures b = randomFeatures(380, 64, rng, &a);
    // Decoys: rougher copies of b's features that a already holds a close copy of, which pass
    // the ratio test towards b but are not what their match's nearest in a is (the mutual check).
    std::normal_distribution<float> N(0, 1);
    for (int i = 0; i < 150; ++i) {
      if (i % 3 == 2) continue;
      cv::Mat row = b.descriptors.row(i).clone();
      for (int k = 0; k < row.cols; ++k) row.at<float>(k) += 0.5f * N(rng) / 8.0f;
      cv::normalize(row, row);
      a.descriptors.push_back(row);
      a.keypoints.push_back(b.keypoints[static_cast<std::size_t>(i)]);
    }
    if (lone)  // a single feature of a has the sign +1
      for (std::size_t i = 0; i < a.keypoints.size(); ++i) a.keypoints[i].laplacian = i == 5 ? 1 : -1;
    for (bool mutual : {true, false})
      for (bool gating : {true, false}) {
        bench::MatchOptions o;
        o.mutual = mutual;
        o.laplacian_gating = gating;
        o.ratio = 0.8;
        o.checks = 32;  // approximate: the answer depends on the search, which must be the same
        const bench::FeatureIndex ia(a, o), ib(b, o);
        const std::vector<bench::FeatureMatch> got = bench::matchFeatures(a, ia, b, ib, o);
        std::vector<bench::FeatureMatch> want;
        for (int i = 0; i < a.descriptors.rows; ++i) {
          int j[2];
          float d[2];
          ib.knn2(a.descriptors.ptr<float>(i), a.keypoints[static_cast<std::size_t>(i)].laplacian, j, d);
          if (j[0] < 0 || j[1] < 0 || d[0] >= o.ratio * d[1]) continue;
          if (mutual) {
            int back[2];
            float bd[2];
            ia.knn2(b.descriptors.ptr<float>(j[0]), b.keypoints[static_cast<std::size_t>(j[0])].laplacian, back, bd);
            if (back[0] != i) {
              ++mutual_rejects;
              continue;
            }
          }
          want.push_back({i, j[0], d[0]});
        }
        ASSERT_GT(want.size(), 50u) << "lone " << lone << " mutual " << mutual << " gating " << gating;
        ASSERT_EQ(got.size(), want.size()) << "lone " << lone << " mutual " << mutual << " gating " << gating;
        for (std::size_t k = 0; k < got.size(); ++k) {
          EXPECT_EQ(got[k].a, want[k].a);
          EXPECT_EQ(got[k].b, want[k].b);
          EXPECT_EQ(got[k].distance, want[k].distance);
        }
      }
  }
  EXPECT_GT(mutual_rejects, 40) << "the decoys must exercise the mutual check";
}

namespace bench {

// Retrieval (selectPairs' `retrieval`): the extra pairs of a sequence lie beyond the window,
// `retrieval` per image at most, and join views that see the same part of the scene far more
// often than pairs drawn at random: on 7-Scenes (every 10th of the 600 frames, a kitchen walked
// round twice), the same view by the ground truth's poses (optical axes within 15 deg, centres
// within 0.5 m): 42 % of the retrieval pairs, 17 % of all pairs beyond the window (measured; at
// 10-30 deg and 0.3-0.5 m it is 2-4.5x the random share throughout).
TEST(Matching, RetrievalPairsFarFramesThatSeeTheSamePlace) {
  const std::string dir = sharedDir() + "/datasets/7scenes-redkitchen";
  if (!std::filesystem::exists(dir + "/frame-000590.color.jpg")) GTEST_SKIP() << "7-Scenes frames 0-599 absent under " << dir;
  std::vector<SurfFeatures> feats;
  std::vector<Eigen::Matrix4d> world_from_cam;
  SurfOptions so;
  so.max_keypoints = 2000;
  for (int f = 0; f < 600; f += 10) {
    char name[64];
    std::snprintf(name, sizeof name, "/frame-%06d", f);
    feats.push_back(detectSurf(cv::imread(dir + name + ".color.jpg", cv::IMREAD_GRAYSCALE), so));
    std::ifstream in(dir + name + ".pose.txt");
    Eigen::Matrix4d T;
    for (int k = 0; k < 16; ++k) in >> T(k / 4, k % 4);
    ASSERT_TRUE(in) << name;
    world_from_cam.push_back(T);
  }
  auto overlap = [&](int i, int j) {
    const Eigen::Matrix4d &a = world_from_cam[static_cast<std::size_t>(i)], &b = world_from_cam[static_cast<std::size_t>(j)];
    const double axes = std::acos(std::clamp(a.block<3, 1>(0, 2).dot(b.block<3, 1>(0, 2)), -1.0, 1.0)) * 180 / M_PI;
    return axes < 15 && (a.block<3, 1>(0, 3) - b.block<3, 1>(0, 3)).norm() < 0.5;
  };
  const int n = static_cast<int>(feats.size()), window = 2, retrieval = 3;
  const auto sequential = selectPairs(feats, PairMode::Sequential, window, 0);
  const auto with = selectPairs(feats, PairMode::Sequential, window, retrieval);
  const std::set<std::pair<int, int>> seq(sequential.begin(), sequential.end());
  int far = 0, far_overlap = 0;  // every pair beyond the window: the rate a random choice would have
  for (int i = 0; i < n; ++i)
    for (int j = i + window + 1; j < n; ++j) {
      ++far;
      far_overlap += overlap(i, j);
    }
  int extra = 0, extra_overlap = 0;
  std::vector<int> per_image(static_cast<std::size_t>(n), 0);
  for (const auto& [i, j] : with) {
    ASSERT_LT(i, j);
    if (seq.count({i, j})) continue;
    EXPECT_GT(j - i, window) << i << "-" << j << " is inside the window but not a sequential pair";
    ++extra;
    extra_overlap += overlap(i, j);
    ++per_image[static_cast<std::size_t>(i)];
    ++per_image[static_cast<std::size_t>(j)];
  }
  EXPECT_EQ(seq.size(), static_cast<std::size_t>((n - window) * window + window * (window - 1) / 2));
  EXPECT_TRUE(std::includes(with.begin(), with.end(), sequential.begin(), sequential.end())) << "retrieval adds pairs, never drops one";
  EXPECT_GE(extra, n * retrieval / 2) << "pairs chosen from both ends coincide at most once";
  EXPECT_LE(extra, n * retrieval);
  for (int i = 0; i < n; ++i) EXPECT_GE(per_image[static_cast<std::size_t>(i)], retrieval) << "image " << i;
  const double base = static_cast<double>(far_overlap) / far, got = static_cast<double>(extra_overlap) / extra;
  RecordProperty("overlap_share", std::to_string(got) + " of " + std::to_string(extra) + " against " + std::to_string(base));
  EXPECT_GT(got, 2 * base) << "retrieval pairs overlapping: " << extra_overlap << " of " << extra << "; all far pairs: " << far_overlap << " of "
                           << far;
}

}  // namespace bench
