// Keypoint refinement by patch alignment (src/features/patch_refine.h) and the sfm pipeline's
// track-level use of it (pipelines/sfm/keypoint_refinement.h): keypoints placed up to 1.2 px off
// in an image that is a known affine warp (scale, rotation, shear, gain and bias) of the first
// are moved back onto the truth; patches that cannot be aligned are refused with their reason.
#include <gtest/gtest.h>

#include <cmath>
#include <opencv2/imgproc.hpp>
#include <random>

#include "pipelines/sfm/keypoint_refinement.h"
#include "src/core/stats.h"
#include "src/features/patch_refine.h"

namespace bench {
namespace {

// Blurred noise: texture at every scale up to a few pixels, the same for every run.
cv::Mat texture(int w, int h, unsigned seed) {
  cv::Mat noise(h, w, CV_32F);
  cv::RNG rng(seed);
  rng.fill(noise, cv::RNG::UNIFORM, 0, 255);
  cv::Mat fine, coarse, img;
  cv::GaussianBlur(noise, fine, cv::Size(0, 0), 1.5);
  cv::GaussianBlur(noise, coarse, cv::Size(0, 0), 5);
  cv::addWeighted(fine, 2.0, coarse, 4.0, -5 * 127.0, img);  // mean 127, deviation about 30
  img.convertTo(img, CV_8U);
  return img;
}

// The second view: x' = A x + t, and 0.8 of the brightness plus 20.
struct Warped {
  cv::Mat image;
  cv::Matx22d A;
  cv::Vec2d t;
  cv::Point2d map(cv::Point2d p) const { return {A(0, 0) * p.x + A(0, 1) * p.y + t[0], A(1, 0) * p.x + A(1, 1) * p.y + t[1]}; }
};

Warped warpOf(const cv::Mat& img, double scale, double angle, double shear) {
  Warped w;
  const double c = std::cos(angle), s = std::sin(angle);
  w.A = cv::Matx22d(scale * c, -scale * s, scale * s, scale * c) * cv::Matx22d(1, shear, 0, 1);
  const cv::Point2d centre(img.cols / 2.0, img.rows / 2.0);
  const cv::Vec2d Ac = w.A * cv::Vec2d(centre.x, centre.y);
  w.t = cv::Vec2d(centre.x - Ac[0], centre.y - Ac[1]);
  const cv::Mat M = (cv::Mat_<double>(2, 3) << w.A(0, 0), w.A(0, 1), w.t[0], w.A(1, 0), w.A(1, 1), w.t[1]);
  cv::warpAffine(img, w.image, M, img.size(), cv::INTER_CUBIC, cv::BORDER_REFLECT);
  w.image.convertTo(w.image, -1, 0.8, 20);
  return w;
}

double median(const std::vector<double>& v) { return percentile(v, 50); }

TEST(PatchRefine, MovesKeypointsOntoAKnownAffineWarp) {
  const cv::Mat a = texture(480, 400, 7);
  const double scale = 1.25, angle = 0.3;
  const Warped b = warpOf(a, scale, angle, 0.08);
  const ImagePyramid pa = buildImagePyramid(a, 5), pb = buildImagePyramid(b.image, 5);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> off(-1.2, 1.2), ang(-0.05, 0.05), sc(0.95, 1.05);
  std::vector<double> before, after;
  int ok = 0, tried = 0;
  for (int y = 140; y <= 260; y += 12)
    for (int x = 160; x <= 320; x += 12)
      for (double sigma : {1.5, 3.0, 6.0}) {
        const cv::Point2d truth = b.map({double(x), double(y)});
        const PatchKeypoint ref{double(x), double(y), sigma, 0.0};
        const PatchKeypoint tgt{truth.x + off(rng), truth.y + off(rng), sigma * scale * sc(rng), angle + ang(rng)};
        const PatchRefineResult r = refineToReference(pa, ref, pb, tgt, PatchRefineOptions());
        ++tried;
        before.push_back(std::hypot(tgt.x - truth.x, tgt.y - truth.y));
        if (!r.ok) continue;
        ++ok;
        EXPECT_GT(r.ncc, 0.85);
        after.push_back(std::hypot(r.x - truth.x, r.y - truth.y));
      }
  EXPECT_GT(ok, 0.9 * tried) << ok << " of " << tried << " aligned";
  ASSERT_FALSE(after.empty());
  EXPECT_GT(median(before), 0.6);
  EXPECT_LT(median(after), 0.05) << "median error after alignment";
  std::sort(after.begin(), after.end());
  EXPECT_LT(after[after.size() * 95 / 100], 0.15) << "95th percentile after alignment";
}

TEST(PatchRefine, RefusesWhatCannotBeAligned) {
  using Why = PatchRefineResult::Why;
  const cv::Mat a = texture(320, 320, 11), other = texture(320, 320, 12);
  cv::Mat flat(320, 320, CV_8U, cv::Scalar(90));
  const ImagePyramid pa = buildImagePyramid(a, 4), po = buildImagePyramid(other, 4), pf = buildImagePyramid(flat, 4);
  const PatchRefineOptions o;
  // A flat reference: nothing to align to.
  EXPECT_EQ(refineToReference(pf, {160, 160, 3, 0}, pa, {160, 160, 3, 0}, o).why, Why::Flat);
  // The patch would leave the image.
  EXPECT_EQ(refineToReference(pa, {4, 160, 3, 0}, pa, {4, 160, 3, 0}, o).why, Why::Outside);
  // Another texture: whatever the alignment does, it is not accepted.
  int accepted = 0;
  for (int y = 80; y <= 240; y += 20)
    for (int x = 80; x <= 240; x += 20) accepted += refineToReference(pa, {double(x), double(y), 3, 0}, po, {double(x), double(y), 3, 0}, o).ok;
  EXPECT_EQ(accepted, 0);
  // The same image: it stays where it is.
  const PatchRefineResult same = refineToReference(pa, {150.3, 170.6, 3, 0}, pa, {150.3, 170.6, 3, 0}, o);
  ASSERT_TRUE(same.ok);
  EXPECT_NEAR(same.x, 150.3, 1e-3);
  EXPECT_NEAR(same.y, 170.6, 1e-3);
  EXPECT_GT(same.ncc, 0.999);
}

// Three views of one texture, a track of every grid point through all three, keypoints placed
// off the truth in each: after the refinement the tracks' keypoints agree with their reference's
// (moved where the reference sees, within a small fraction of a pixel), and the reference stays.
TEST(KeypointRefinement, TracksAlignedToTheirReference) {
  const cv::Mat a = texture(480, 400, 21);
  const Warped b = warpOf(a, 1.15, 0.1, 0.0), c = warpOf(a, 0.9, -0.15, 0.05);
  std::vector<cv::Mat> gray = {a, b.image, c.image};
  std::vector<std::vector<PatchKeypoint>> kp(3);
  std::vector<cv::Point2d> truth_b, truth_c;
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> off(-1.0, 1.0);
  for (int y = 150; y <= 250; y += 20)
    for (int x = 170; x <= 310; x += 20) {
      truth_b.push_back(b.map({double(x), double(y)}));
      truth_c.push_back(c.map({double(x), double(y)}));
      kp[0].push_back({double(x), double(y), 3.0, 0.0});
      kp[1].push_back({truth_b.back().x + off(rng), truth_b.back().y + off(rng), 3.0 * 1.15, 0.1});
      kp[2].push_back({truth_c.back().x + off(rng), truth_c.back().y + off(rng), 3.0 * 0.9, -0.15});
    }
  // Image 0 is matched with both others, they not with each other: its features are the references.
  const int n = static_cast<int>(kp[0].size());
  std::vector<VerifiedPair> verified = {{0, 1, {}}, {0, 2, {}}};
  for (int k = 0; k < n; ++k) {
    verified[0].matches.emplace_back(k, k);
    verified[1].matches.emplace_back(k, k);
  }
  const std::vector<std::vector<PatchKeypoint>> detected = kp;
  const KeypointRefinementStats st = refineTrackKeypoints(gray, kp, verified, PatchRefineOptions(), 2);
  EXPECT_EQ(st.tracks, static_cast<std::size_t>(n));
  EXPECT_EQ(st.features, static_cast<std::size_t>(2 * n));
  EXPECT_GT(st.aligned, static_cast<std::size_t>(1.8 * n));
  ASSERT_TRUE(st.median_shift_px.has_value());
  EXPECT_GT(*st.median_shift_px, 0.3);
  std::vector<double> err;
  for (int k = 0; k < n; ++k) {
    EXPECT_EQ(kp[0][static_cast<std::size_t>(k)].x, detected[0][static_cast<std::size_t>(k)].x);
    err.push_back(std::hypot(kp[1][static_cast<std::size_t>(k)].x - truth_b[static_cast<std::size_t>(k)].x,
                             kp[1][static_cast<std::size_t>(k)].y - truth_b[static_cast<std::size_t>(k)].y));
    err.push_back(std::hypot(kp[2][static_cast<std::size_t>(k)].x - truth_c[static_cast<std::size_t>(k)].x,
                             kp[2][static_cast<std::size_t>(k)].y - truth_c[static_cast<std::size_t>(k)].y));
  }
  EXPECT_LT(median(err), 0.05);
  // Another texture in the second and third views: nothing aligns, and no shift is made up.
  std::vector<cv::Mat> other = {a, texture(480, 400, 22), texture(480, 400, 23)};
  std::vector<std::vector<PatchKeypoint>> kq = detected;
  const KeypointRefinementStats none = refineTrackKeypoints(other, kq, verified, PatchRefineOptions(), 2);
  EXPECT_EQ(none.features, static_cast<std::size_t>(2 * n));
  EXPECT_EQ(none.aligned, 0u);
  EXPECT_FALSE(none.median_shift_px.has_value());
  for (int i = 1; i < 3; ++i)
    for (int k = 0; k < n; ++k)
      EXPECT_EQ(kq[static_cast<std::size_t>(i)][static_cast<std::size_t>(k)].x, detected[static_cast<std::size_t>(i)][static_cast<std::size_t>(k)].x);
}

}  // namespace
}  // namespace bench
