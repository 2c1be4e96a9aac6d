// The incremental mapper's units, each on its own: feature tracks, the initial pair's candidates
// and checks, the choice of the next image (src/sfm/tracks.h, initial_pair.h, next_image.h), and
// the mapper's steps one by one (src/sfm/mapper.h).
#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <set>
#include <tuple>
#include <string>
#include <vector>

#include "src/sfm/incremental.h"
#include "src/sfm/initial_pair.h"
#include "src/sfm/mapper.h"
#include "src/sfm/next_image.h"
#include "src/sfm/tracks.h"
#include "src/sfm/triangulation.h"

namespace bench {
namespace {

VerifiedPair pair(int a, int b, std::vector<std::pair<int, int>> m) { return VerifiedPair{a, b, std::move(m)}; }

TEST(Tracks, MatchesChainIntoOneTrackPerComponent) {
  // Three images of three features. (0,0)-(1,0)-(2,2) chain through two pairs; (0,1)-(1,1) and
  // (1,2)-(2,0) are two-view tracks; (0,2) and (2,1) are matched to nothing.
  const FeatureTracks t = buildTracks({3, 3, 3}, {pair(0, 1, {{0, 0}, {1, 1}}), pair(1, 2, {{0, 2}, {2, 0}})}, false);
  ASSERT_EQ(t.tracks.size(), 3u);
  EXPECT_EQ(t.tracks[0], (std::vector<Feature>{{0, 0}, {1, 0}, {2, 2}}));  // by first feature, (image, keypoint) order
  EXPECT_EQ(t.tracks[1], (std::vector<Feature>{{0, 1}, {1, 1}}));
  EXPECT_EQ(t.tracks[2], (std::vector<Feature>{{1, 2}, {2, 0}}));
  EXPECT_EQ(t.ambiguous, (std::vector<char>{0, 0, 0}));
  EXPECT_EQ(t.ambiguous_components, 0);
  for (std::size_t k = 0; k < t.tracks.size(); ++k)
    for (const auto& [img, kp] : t.tracks[k]) EXPECT_EQ(t.trackOf(img, kp), static_cast<int>(k));
  EXPECT_EQ(t.trackOf(0, 2), -1);
  EXPECT_EQ(t.trackOf(2, 1), -1);
  EXPECT_EQ(t.features(), 9);
  EXPECT_EQ(t.featureId(2, 1), 7);

  // min_length 3 (COLMAP's tri_ignore_two_view_tracks): the two-view tracks are not tracks.
  const FeatureTracks three = buildTracks({3, 3, 3}, {pair(0, 1, {{0, 0}, {1, 1}}), pair(1, 2, {{0, 2}, {2, 0}})}, false, 3, 3);
  ASSERT_EQ(three.tracks.size(), 1u);
  EXPECT_EQ(three.tracks[0], (std::vector<Feature>{{0, 0}, {1, 0}, {2, 2}}));
  EXPECT_EQ(three.trackOf(0, 0), 0);
  EXPECT_EQ(three.trackOf(0, 1), -1);
  EXPECT_EQ(three.trackOf(1, 2), -1);
  EXPECT_EQ(buildTracks({3, 3, 3}, {pair(0, 1, {{0, 0}, {1, 1}}), pair(1, 2, {{0, 2}, {2, 0}})}, false, 3, 4).tracks.size(), 0u);
}

TEST(Tracks, TwoFeaturesOfOneImageDropOrFlagTheComponent) {
  // (0,0)-(1,0)-(2,0)-(0,1): the loop comes back to image 0 on another feature, so one of the
  // three matches is wrong. (0,2)-(1,2) is a sound track beside it.
  const std::vector<VerifiedPair> pairs = {pair(0, 1, {{0, 0}, {2, 2}}), pair(1, 2, {{0, 0}}), pair(2, 0, {{0, 1}})};
  const FeatureTracks dropped = buildTracks({3, 3, 3}, pairs, false);
  EXPECT_EQ(dropped.ambiguous_components, 1);
  ASSERT_EQ(dropped.tracks.size(), 1u);
  EXPECT_EQ(dropped.tracks[0], (std::vector<Feature>{{0, 2}, {1, 2}}));
  EXPECT_EQ(dropped.trackOf(0, 0), -1);
  EXPECT_EQ(dropped.trackOf(0, 1), -1);

  const FeatureTracks kept = buildTracks({3, 3, 3}, pairs, true);
  EXPECT_EQ(kept.ambiguous_components, 1);
  ASSERT_EQ(kept.tracks.size(), 2u);
  EXPECT_EQ(kept.tracks[0], (std::vector<Feature>{{0, 0}, {0, 1}, {1, 0}, {2, 0}}));
  EXPECT_EQ(kept.ambiguous, (std::vector<char>{1, 0}));
  EXPECT_EQ(kept.trackOf(0, 1), 0);

  // Four features over three images is more than one per image: dropped all the same.
  const FeatureTracks chain = buildTracks({3, 3, 3}, pairs, true, 1);
  EXPECT_EQ(chain.ambiguous_components, 1);
  ASSERT_EQ(chain.tracks.size(), 1u);
  EXPECT_EQ(chain.ambiguous, (std::vector<char>{0}));
}

// Guided matching's links are weak (VerifiedPair::weak_from): they join two tracks only when the
// two have no image in common. The same matches as strong links make the loop of the test above.
TEST(Tracks, AWeakLinkExtendsATrackButNeverJoinsTwoFeaturesOfOneImage) {
  std::vector<VerifiedPair> pairs = {pair(0, 1, {{0, 0}, {2, 2}}), pair(1, 2, {{0, 0}}), pair(2, 0, {{0, 1}, {1, 2}})};
  pairs[2].weak_from = 0;  // both links of (2, 0) are weak
  const FeatureTracks t = buildTracks({3, 3, 3}, pairs, false);
  EXPECT_EQ(t.ambiguous_components, 0);
  ASSERT_EQ(t.tracks.size(), 2u);
  // (2,0)-(0,1) would bring (0,1) into the track of (0,0): refused, the track stays as it was.
  EXPECT_EQ(t.tracks[0], (std::vector<Feature>{{0, 0}, {1, 0}, {2, 0}}));
  EXPECT_EQ(t.trackOf(0, 1), -1);
  // (2,1)-(0,2) extends (0,2)-(1,2) to a third image.
  EXPECT_EQ(t.tracks[1], (std::vector<Feature>{{0, 2}, {1, 2}, {2, 1}}));
  // Strong, the same links make the component ambiguous (and it is dropped).
  pairs[2].weak_from = static_cast<std::size_t>(-1);
  EXPECT_EQ(buildTracks({3, 3, 3}, pairs, false).ambiguous_components, 1);
  // A weak link between two weakly joined components: checked against what it has joined so far.
  std::vector<VerifiedPair> chain = {pair(0, 1, {{0, 0}}), pair(1, 2, {{0, 0}}), pair(2, 0, {{0, 1}})};
  for (VerifiedPair& p : chain) p.weak_from = 0;
  const FeatureTracks c = buildTracks({3, 3, 3}, chain, false);
  EXPECT_EQ(c.ambiguous_components, 0);
  ASSERT_EQ(c.tracks.size(), 1u);
  EXPECT_EQ(c.tracks[0], (std::vector<Feature>{{0, 0}, {1, 0}, {2, 0}}));
}

TEST(Tracks, PairsThatNameMissingImagesOrKeypointsAreErrors) {
  EXPECT_THROW(buildTracks({3, 3}, {pair(0, 2, {{0, 0}})}, false), std::invalid_argument);
  EXPECT_THROW(buildTracks({3, 3}, {pair(1, 1, {{0, 1}})}, false), std::invalid_argument);
  EXPECT_THROW(buildTracks({3, 3}, {pair(0, 1, {{0, 3}})}, false), std::invalid_argument);
  EXPECT_THROW(buildTracks({3, 3}, {pair(0, 1, {{-1, 0}})}, false), std::invalid_argument);
  EXPECT_NO_THROW(buildTracks({3, 3}, {pair(0, 1, {{2, 2}})}, false));
}

std::vector<VerifiedPair> pairsWithMatches(const std::vector<int>& counts) {
  std::vector<VerifiedPair> out;
  for (int n : counts) out.push_back(pair(0, 1, std::vector<std::pair<int, int>>(static_cast<std::size_t>(n), {0, 0})));
  return out;
}

TEST(InitialPair, CandidatesByMatchesCutAtTheMinimum) {
  const std::vector<VerifiedPair> pairs = pairsWithMatches({10, 80, 70, 200, 61, 59});
  InitialPairOptions o;  // at least 60 matches
  EXPECT_EQ(initialPairCandidates(pairs, o), (std::vector<std::size_t>{3, 1, 2, 4}));
  o.candidates = 2;  // the pairs verified at most (by the mapper): all candidates are listed
  EXPECT_EQ(initialPairCandidates(pairs, o), (std::vector<std::size_t>{3, 1, 2, 4}));
  EXPECT_TRUE(homographyExplains(71, 100, o));  // more than 0.7 of the matches: refused whatever the essential matrix
  EXPECT_FALSE(homographyExplains(70, 100, o));
  o.min_matches = 75;
  EXPECT_EQ(initialPairCandidates(pairs, o), (std::vector<std::size_t>{3, 1}));
  o.min_matches = 201;
  EXPECT_TRUE(initialPairCandidates(pairs, o).empty());
}

// A video: ten frames 3 cm apart along x, 200 points 2.5-3.5 m ahead; the nearer two frames
// are, the more points they share. The pairs with the most matches are the neighbours, whose
// parallax a homography explains: they cannot start the model, and must not use up the
// candidates (3 here) before a pair with baseline is tried.
TEST(InitialPair, PairsAHomographyExplainsDoNotUseUpTheCandidates) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> U(-1, 1);
  std::normal_distribution<double> N(0, 0.2);
  const Intrinsics K{500, 500, 320, 240, 640, 480};
  const int n = 10, points = 200;
  std::vector<Vec3> X;
  for (int p = 0; p < points; ++p) X.emplace_back(U(rng), 0.8 * U(rng), 3 + 0.5 * U(rng));
  std::vector<std::vector<Eigen::Vector2d>> kps(n);
  for (int c = 0; c < n; ++c)
    for (const Vec3& x : X) {
      const Vec3 y = x - Vec3(0.03 * c, 0, 0);
      kps[static_cast<std::size_t>(c)].emplace_back(K.fx * y.x() / y.z() + K.cx + N(rng), K.fy * y.y() / y.z() + K.cy + N(rng));
    }
  std::vector<VerifiedPair> pairs;
  for (int a = 0; a < n; ++a)
    for (int b = a + 1; b < n; ++b) {
      std::vector<std::pair<int, int>> m;
      for (int p = 0; p < points - 12 * (b - a - 1); ++p) m.emplace_back(p, p);
      pairs.push_back(pair(a, b, m));
    }
  IncrementalOptions o;
  o.init.candidates = 3;
  const Reconstruction r = reconstructIncremental(kps, pairs, K, o);
  EXPECT_EQ(std::count(r.registered.begin(), r.registered.end(), 1), n) << r.failure[0];
  EXPECT_EQ(r.init_relaxations, 0);
  // A homography explains every pair when it may be off by 12 px: the failure says so.
  IncrementalOptions loose = o;
  loose.init_verify_px = 12;
  const Reconstruction none = reconstructIncremental(kps, pairs, K, loose);
  EXPECT_EQ(std::count(none.registered.begin(), none.registered.end(), 1), 0);
  EXPECT_NE(none.failure[0].find(
                "of the 45 pairs with 60 verified matches or more, 45 pairs skipped: a homography explains more than 70 % of their matches"),
            std::string::npos)
      << none.failure[0];
}

TEST(InitialPair, RejectionsSayWhy) {
  InitialPairOptions o;  // 50 inliers, homography at most 0.7 of them
  o.min_parallax_deg = 0;
  TwoViewResult tv;
  EXPECT_EQ(initialPairRejection(tv, 0, o), "no essential matrix");
  tv.ok = true;
  tv.inliers.assign(49, 0);
  EXPECT_EQ(initialPairRejection(tv, 5, o), "49 inliers (fewer than 50)");
  tv.inliers.assign(100, 0);
  tv.homography_inliers = 71;
  EXPECT_NE(initialPairRejection(tv, 5, o).find("a homography explains 71 of the 100 inliers"), std::string::npos);
  tv.homography_inliers = 70;
  EXPECT_EQ(initialPairRejection(tv, 0.1, o), "");
  o.min_parallax_deg = 4;
  EXPECT_EQ(initialPairRejection(tv, 3.99, o), "its inliers' rays meet at a median 3.99 deg (less than init_min_parallax_deg, 4)");
  EXPECT_EQ(initialPairRejection(tv, 4, o), "");
  o.max_homography_ratio = 0.5;
  EXPECT_NE(initialPairRejection(tv, 4, o), "");
}

TEST(NextImage, TheOneThatSeesMostTriangulatedTracksAboveTheMinimum) {
  // Four images of four features, each matched with image 0; image 3 only on features 0 and 1.
  const std::vector<VerifiedPair> pairs = {pair(0, 1, {{0, 0}, {1, 1}, {2, 2}, {3, 3}}), pair(0, 2, {{0, 0}, {1, 1}, {2, 2}, {3, 3}}),
                                           pair(0, 3, {{0, 0}, {1, 1}})};
  const FeatureTracks t = buildTracks({4, 4, 4, 4}, pairs, false);
  ASSERT_EQ(t.tracks.size(), 4u);
  const std::vector<char> registered = {1, 0, 0, 0};
  const std::vector<char> has_point = {1, 1, 1, 0};                              // tracks 0-2 triangulated
  EXPECT_EQ(chooseNextImage(t, {4, 4, 4, 4}, registered, has_point, {}, 2), 1);  // 1 and 2 tie at 3: the lower
  EXPECT_EQ(chooseNextImage(t, {4, 4, 4, 4}, registered, has_point, {1}, 2), 2);
  EXPECT_EQ(chooseNextImage(t, {4, 4, 4, 4}, registered, has_point, {1, 2}, 2), 3);   // 2 correspondences
  EXPECT_EQ(chooseNextImage(t, {4, 4, 4, 4}, registered, has_point, {1, 2}, 3), -1);  // below the minimum
  EXPECT_EQ(chooseNextImage(t, {4, 4, 4, 4}, {1, 1, 1, 1}, has_point, {}, 1), -1);    // all registered
  EXPECT_EQ(chooseNextImage(t, {4, 4, 4, 4}, registered, {0, 0, 0, 0}, {}, 1), -1);   // nothing triangulated
}

// `n` cameras 0.5 m apart on x, looking along z at a point 4 m away.
struct Views {
  Intrinsics K{500, 500, 320, 240};
  std::vector<CameraPose> cams;
  Vec3 X{0.3, -0.2, 4.0};
  std::vector<Eigen::Vector2d> px;
  explicit Views(int n = 3) {
    for (int i = 0; i < n; ++i) {
      CameraPose c;
      c.t = -Vec3(0.5 * i, 0, 0);
      cams.push_back(c);
      px.push_back(K.project(c.toCamera(X)));
    }
  }
};

TEST(Triangulation, TheTracksPointWithTheObservationsThatFitIt) {
  Views v;
  const double deg = M_PI / 180;
  std::optional<TrackPoint> p = triangulateTrackPoint(v.cams, v.px, v.K, 1.5 * deg, 4.0);
  ASSERT_TRUE(p.has_value());
  EXPECT_LT((p->X - v.X).norm(), 1e-9);
  EXPECT_EQ(p->kept, (std::vector<std::size_t>{0, 1, 2}));
  // Six views, the last one wrong by 15 px: the point comes from all six, the ones kept fit it, the last is not.
  Views six(6);
  six.px[5] += Eigen::Vector2d(15, 0);
  p = triangulateTrackPoint(six.cams, six.px, six.K, 1.5 * deg, 4.0);
  ASSERT_TRUE(p.has_value());
  EXPECT_GE(p->kept.size(), 4u);
  for (std::size_t i : p->kept) {
    EXPECT_NE(i, 5u) << "the wrong observation is kept";
    EXPECT_LT(reprojectionError(six.cams[i], six.K, p->X, six.px[i]), 4.0) << i;
  }
  // Three views whose rays meet at 14 degrees: not enough when 20 are asked for; one view is not a point.
  EXPECT_FALSE(triangulateTrackPoint(v.cams, v.px, v.K, 20 * deg, 4.0).has_value());
  EXPECT_FALSE(triangulateTrackPoint({v.cams[0]}, {v.px[0]}, v.K, 0, 4.0).has_value());
}

TEST(Triangulation, APointKeepsTheObservationsWithinTheThresholdOrIsDropped) {
  Views v;
  const double deg = M_PI / 180;
  EXPECT_EQ(observationsToKeep(v.X, v.cams, v.px, v.K, 2.0, 0.75 * deg), (std::vector<std::size_t>{0, 1, 2}));
  v.px[1] += Eigen::Vector2d(0, 3);
  EXPECT_EQ(observationsToKeep(v.X, v.cams, v.px, v.K, 2.0, 0.75 * deg), (std::vector<std::size_t>{0, 2}));
  v.px[2] += Eigen::Vector2d(3, 0);
  EXPECT_TRUE(observationsToKeep(v.X, v.cams, v.px, v.K, 2.0, 0.75 * deg).empty());  // one left: dropped
  v = Views();
  EXPECT_TRUE(observationsToKeep(v.X, v.cams, v.px, v.K, 2.0, 20 * deg).empty());  // the rays meet at too small an angle
}

// A pair with fewer matches than the initial pair's thresholds ask for starts the model once
// they are halved, as COLMAP's mapper relaxes them (weak texture, small images); the thresholds
// never go below 15, so 12 matches still start nothing.
TEST(Incremental, TheInitialPairsThresholdsAreRelaxedWhenNoPairMeetsThem) {
  auto scene = [](int points) {
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> U(-1, 1);
    const Intrinsics K{500, 500, 320, 240, 640, 480};
    std::vector<std::vector<Eigen::Vector2d>> kps(3);
    for (int p = 0; p < points; ++p) {
      const Vec3 X(2 * U(rng), 1.5 * U(rng), 6 + U(rng));
      for (int c = 0; c < 3; ++c) {
        const Vec3 x = X - Vec3(0.6 * c, 0, 0);  // cameras 0.6 m apart along x, looking along z
        kps[static_cast<std::size_t>(c)].emplace_back(K.fx * x.x() / x.z() + K.cx, K.fy * x.y() / x.z() + K.cy);
      }
    }
    std::vector<std::pair<int, int>> m;
    for (int p = 0; p < points; ++p) m.emplace_back(p, p);
    return std::make_tuple(kps, std::vector<VerifiedPair>{pair(0, 1, m), pair(0, 2, m), pair(1, 2, m)}, K);
  };
  const auto [kps, pairs, K] = scene(40);
  IncrementalOptions o;  // init: 60 matches, 50 inliers, 30 points
  const Reconstruction r = reconstructIncremental(kps, pairs, K, o);
  EXPECT_EQ(r.init_relaxations, 1) << "60/50/30 -> 30/25/15";
  EXPECT_EQ(std::count(r.registered.begin(), r.registered.end(), 1), 3);
  const auto [few, few_pairs, K2] = scene(12);
  const Reconstruction none = reconstructIncremental(few, few_pairs, K2, o);
  EXPECT_EQ(none.init_relaxations, 2);
  EXPECT_EQ(std::count(none.registered.begin(), none.registered.end(), 1), 0);
  EXPECT_NE(none.failure[0].find("no image pair has 60 verified matches (init_min_matches); nor with its thresholds halved 2 times (15 matches, 15 "
                                 "inliers, 15 points): no image pair has 15 verified matches"),
            std::string::npos)
      << none.failure[0];
  o.init.min_parallax_deg = 5;  // asked of the pair as well: the reason says it was relaxed too
  const Reconstruction none5 = reconstructIncremental(few, few_pairs, K2, o);
  EXPECT_EQ(std::count(none5.registered.begin(), none5.registered.end(), 1), 0);
  EXPECT_NE(none5.failure[0].find("(at each of these, init_min_parallax_deg 5 was halved, then dropped)"), std::string::npos) << none5.failure[0];
}

// Six cameras on an arc 6 m from the origin (10 deg apart), looking at it, and 400 points in a
// 2 m cube seen by overlapping runs of them: A (200 points) by images 0-3, C (100) by 2-5, B
// (100) by 3-5. Keypoints are the exact projections plus `noise_px`; every pair of images is
// "verified" with the matches of the points both see. A seventh image (6) has 30 keypoints at
// random pixels, matched to image 0's first 30: it cannot register.
struct ArcScene {
  Intrinsics K{500, 500, 320, 240, 640, 480};
  std::vector<CameraPose> cams;
  std::vector<Vec3> points;
  std::vector<std::vector<Eigen::Vector2d>> kps;
  std::vector<VerifiedPair> pairs;
  explicit ArcScene(double noise_px) {
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> U(-1, 1);
    std::normal_distribution<double> N(0, noise_px);
    for (int i = 0; i < 6; ++i) {
      const double a = (i - 2.5) * 10 * M_PI / 180;
      const Vec3 c(6 * std::sin(a), 0.3 * U(rng), -6 * std::cos(a));
      const Vec3 z = -c.normalized(), x = Vec3(0, 1, 0).cross(z).normalized(), y = z.cross(x);
      CameraPose cam;
      cam.R.row(0) = x.transpose();
      cam.R.row(1) = y.transpose();
      cam.R.row(2) = z.transpose();
      cam.t = -cam.R * c;
      cams.push_back(cam);
    }
    auto sees = [](int p, int i) { return p < 200 ? i <= 3 : p < 300 ? i >= 2 : i >= 3; };
    kps.resize(7);
    std::vector<std::vector<int>> kp_of(400, std::vector<int>(6, -1));
    for (int p = 0; p < 400; ++p) {
      points.emplace_back(U(rng), U(rng), U(rng));
      for (int i = 0; i < 6; ++i)
        if (sees(p, i)) {
          kp_of[static_cast<std::size_t>(p)][static_cast<std::size_t>(i)] = static_cast<int>(kps[static_cast<std::size_t>(i)].size());
          kps[static_cast<std::size_t>(i)].push_back(K.project(cams[static_cast<std::size_t>(i)].toCamera(points.back())) +
                                                     Eigen::Vector2d(N(rng), N(rng)));
        }
    }
    for (int i = 0; i < 6; ++i)
      for (int j = i + 1; j < 6; ++j) {
        VerifiedPair vp{i, j, {}};
        for (const auto& k : kp_of)
          if (k[static_cast<std::size_t>(i)] >= 0 && k[static_cast<std::size_t>(j)] >= 0)
            vp.matches.emplace_back(k[static_cast<std::size_t>(i)], k[static_cast<std::size_t>(j)]);
        if (!vp.matches.empty()) pairs.push_back(vp);
      }
    VerifiedPair wrong{0, 6, {}};
    for (int k = 0; k < 30; ++k) {
      kps[6].emplace_back(320 + 300 * U(rng), 240 + 220 * U(rng));
      wrong.matches.emplace_back(k, k);
    }
    pairs.push_back(wrong);
  }
  // The rotation of camera b relative to camera a: the same in any similarity frame.
  static Mat3 relative(const CameraPose& a, const CameraPose& b) { return b.R * a.R.transpose(); }
};

double angleDeg(const Mat3& R) { return std::acos(std::clamp((R.trace() - 1) / 2, -1.0, 1.0)) * 180 / M_PI; }

// The model's reprojection RMS over every observation, and the largest error.
std::pair<double, double> reprojection(const Reconstruction& m, const ArcScene& s) {
  double sum = 0, worst = 0;
  long n = 0;
  for (std::size_t p = 0; p < m.points.size(); ++p)
    for (const auto& [img, kp] : m.point_obs[p]) {
      const Vec3 xc = m.cam_from_world[static_cast<std::size_t>(img)].toCamera(m.points[p]);
      const double e = (m.K.project(xc) - s.kps[static_cast<std::size_t>(img)][static_cast<std::size_t>(kp)]).norm();
      sum += e * e;
      worst = std::max(worst, e);
      ++n;
    }
  return {n ? std::sqrt(sum / static_cast<double>(n)) : 0.0, worst};
}

// The steps one by one, as run() orders them: initialise starts a model from a pair, nextImage
// chooses an image that sees triangulated tracks, registerImage places it (its rotation relative
// to the first image's as the truth's), triangulateNew makes the points its registration makes
// triangulable, an image with no true correspondences is refused with its reason, and nextImage
// offers nothing once every other image is registered or rejected.
TEST(IncrementalMapper, StepsOneByOneRegisterTheSceneAndRefuseTheImageThatCannot) {
  const ArcScene s(0.0);
  IncrementalOptions o;
  IncrementalMapper m(s.kps, s.pairs, s.K, o, {}, {});
  EXPECT_EQ(std::count(m.model().registered.begin(), m.model().registered.end(), 1), 0);
  ASSERT_EQ(m.initialise(), "");
  EXPECT_EQ(std::count(m.model().registered.begin(), m.model().registered.end(), 1), 2);
  std::size_t points = m.model().points.size();
  EXPECT_GE(points, 100u);
  std::set<int> rejected;
  int new_points = 0;
  std::vector<int> order;
  for (int next = m.nextImage(rejected); next >= 0; next = m.nextImage(rejected)) {
    EXPECT_FALSE(m.model().registered[static_cast<std::size_t>(next)]) << "an image registered already is offered again";
    if (!m.registerImage(next)) {
      rejected.insert(next);
      continue;
    }
    order.push_back(next);
    const int made = m.triangulateNew(next);
    EXPECT_EQ(m.model().points.size(), points + static_cast<std::size_t>(made)) << "triangulateNew returns the points it made";
    new_points += made;
    points = m.model().points.size();
  }
  // Images 0-5 registered, 6 refused with its reason; the points of C and B came with later images.
  EXPECT_EQ(std::count(m.model().registered.begin(), m.model().registered.end(), 1), 6);
  EXPECT_FALSE(m.model().registered[6]);
  EXPECT_EQ(rejected, std::set<int>{6});
  EXPECT_FALSE(m.model().failure[6].empty());
  EXPECT_GE(new_points, 100) << "B: the tracks only later images see";
  EXPECT_EQ(m.model().points.size(), 400u) << "every point, once";
  EXPECT_EQ(order.size(), 4u);
  int first = -1;
  for (int i = 0; i < 6; ++i)
    if (m.model().registered[static_cast<std::size_t>(i)] && first < 0) first = i;
  for (int i = 0; i < 6; ++i)
    EXPECT_LT(angleDeg(ArcScene::relative(m.model().cam_from_world[static_cast<std::size_t>(first)],
                                          m.model().cam_from_world[static_cast<std::size_t>(i)]) *
                       ArcScene::relative(s.cams[static_cast<std::size_t>(first)], s.cams[static_cast<std::size_t>(i)]).transpose()),
              1e-3)
        << "image " << i;
  // Every image but 6 registered: nothing left to offer (6 was refused since the last change).
  EXPECT_EQ(m.nextImage(rejected), -1);
}

// Adjustment and filtering on noisy keypoints (0.7 px): cameras registered by PnP and points by
// DLT alone are not the least-squares model; a local adjustment lowers the reprojection error, a
// global one lowers it further, and filterOutliers leaves no observation beyond its threshold
// (removing some at a threshold below the noise).
TEST(IncrementalMapper, AdjustmentsLowerTheErrorAndTheFilterKeepsObservationsWithinItsThreshold) {
  const ArcScene s(0.7);
  IncrementalOptions o;
  IncrementalMapper m(s.kps, s.pairs, s.K, o, {}, {});
  ASSERT_EQ(m.initialise(), "");
  std::set<int> rejected;
  int last = -1;
  for (int next = m.nextImage(rejected); next >= 0; next = m.nextImage(rejected)) {
    if (!m.registerImage(next)) {
      rejected.insert(next);
      continue;
    }
    m.triangulateNew(next);
    last = next;
  }
  ASSERT_GE(last, 0);
  const double unadjusted = reprojection(m.model(), s).first;
  m.localAdjust(last);
  const double local = reprojection(m.model(), s).first;
  m.globalAdjust();
  const double global = reprojection(m.model(), s).first;
  std::printf("reprojection rms: %.3f px registered, %.3f after a local adjustment, %.3f after a global one\n", unadjusted, local, global);
  EXPECT_LT(local, unadjusted);
  EXPECT_LT(global, local);
  EXPECT_LT(global, 1.0) << "about the keypoints' noise (0.7 px a coordinate)";
  long before = 0;
  for (const auto& obs : m.model().point_obs) before += static_cast<long>(obs.size());
  m.setOutlierThreshold(0.8);
  m.filterOutliers();
  long after = 0;
  for (const auto& obs : m.model().point_obs) after += static_cast<long>(obs.size());
  EXPECT_LT(after, before) << "errors above 0.8 px are common at 0.7 px of noise";
  EXPECT_GT(after, before / 4);
  EXPECT_LT(reprojection(m.model(), s).second, 0.8) << "an observation beyond the threshold was kept";
}

// run() is those steps in order and ends with the final refinement: the same six images, the
// seventh refused with "not registered" or its registration's reason.
TEST(IncrementalMapper, RunIsTheStepsInOrder) {
  const ArcScene s(0.7);
  IncrementalOptions o;
  IncrementalMapper m(s.kps, s.pairs, s.K, o, {}, {});
  const Reconstruction r = m.run();
  EXPECT_EQ(std::count(r.registered.begin(), r.registered.end(), 1), 6);
  EXPECT_FALSE(r.registered[6]);
  EXPECT_FALSE(r.failure[6].empty());
  for (int i = 0; i < 6; ++i) EXPECT_TRUE(r.failure[static_cast<std::size_t>(i)].empty()) << r.failure[static_cast<std::size_t>(i)];
  EXPECT_LT(reprojection(r, s).second, o.final_reproj_px) << "the final filter's threshold";
  const Reconstruction via = reconstructIncremental(s.kps, s.pairs, s.K, o);
  EXPECT_EQ(via.registered, r.registered);
  EXPECT_EQ(via.points.size(), r.points.size());
}

// The initial pair asked to have parallax (init_min_parallax_deg, COLMAP's init_min_tri_angle):
// on the arc (cameras 10 deg apart) the pair with the most matches is two neighbours; asked for
// 25 deg, the model starts from images 0 and 3 (30 deg apart, the 200 points of A), the nearer
// pairs refused and not counted against init_candidates, and registers the same six images. Asked
// for more than any pair has (90 deg), the parallax is halved (45, then 22.5) and a pair with at
// least that starts the model; with min_angle_deg 0 it is dropped at once, and the model starts
// from the pair it would without the rule. The pipeline reports the pair and its parallax.
TEST(IncrementalMapper, TheInitialPairHasTheParallaxAskedFor) {
  const ArcScene s(0.0);
  IncrementalOptions o;
  o.init.min_parallax_deg = 0;
  const Reconstruction any = IncrementalMapper(s.kps, s.pairs, s.K, o, {}, {}).run();
  ASSERT_EQ(any.initial_pair.size(), 2u);
  EXPECT_LT(any.initial_parallax_deg, 25);
  o.init.min_parallax_deg = 25;
  o.init.candidates = 1;
  const Reconstruction wide = IncrementalMapper(s.kps, s.pairs, s.K, o, {}, {}).run();
  EXPECT_EQ(wide.initial_pair, (std::vector<int>{0, 3}));
  EXPECT_GE(wide.initial_parallax_deg, 25);
  EXPECT_EQ(wide.parallax_relaxations, 0);
  EXPECT_EQ(std::count(wide.registered.begin(), wide.registered.end(), 1), 6);
  o.init.min_parallax_deg = 90;
  const Reconstruction halved = IncrementalMapper(s.kps, s.pairs, s.K, o, {}, {}).run();
  EXPECT_EQ(halved.parallax_relaxations, 2) << "90 -> 45 -> 22.5 deg";
  EXPECT_EQ(halved.init_relaxations, 0) << "the counts are kept";
  EXPECT_EQ(halved.initial_pair, (std::vector<int>{0, 3}));
  EXPECT_EQ(std::count(halved.registered.begin(), halved.registered.end(), 1), 6);
  o.init.candidates = IncrementalOptions().init.candidates;
  o.min_angle_deg = 0;
  o.init.min_parallax_deg = 0;
  const Reconstruction plain = IncrementalMapper(s.kps, s.pairs, s.K, o, {}, {}).run();
  o.init.min_parallax_deg = 90;
  const Reconstruction dropped = IncrementalMapper(s.kps, s.pairs, s.K, o, {}, {}).run();
  EXPECT_EQ(dropped.parallax_relaxations, 1) << "nothing to halve towards: dropped at once";
  EXPECT_EQ(dropped.initial_pair, plain.initial_pair);
  std::printf("initial pair: %d-%d at %.1f deg asked for nothing, %d-%d at %.1f deg asked for 25, %d-%d at %.1f asked for 90 (halved)\n",
              any.initial_pair[0], any.initial_pair[1], any.initial_parallax_deg, wide.initial_pair[0], wide.initial_pair[1],
              wide.initial_parallax_deg, halved.initial_pair[0], halved.initial_pair[1], halved.initial_parallax_deg);
}

// A model of two images is no model: the arc with an island beside it, two more images (7 and 8)
// that see 350 points of their own and nothing of the arc's, the pair with the most matches. The
// model starts from the island, which no other image shares, registers nothing more, and is
// dropped (model_restarts 1); the next pair starts the arc's model, and its six images register
// as without the island. With the island's pair the only one (the arc's pairs removed) nothing
// can start a model after it: every image says so, and why.
TEST(IncrementalMapper, AModelOfTheInitialPairAloneIsDroppedForTheNextPairs) {
  ArcScene s(0.5);
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> U(-1, 1);
  s.kps.resize(9);
  VerifiedPair island{7, 8, {}};
  for (int k = 0; k < 350; ++k) {  // the arc's best pair (2-3) has 300
    const Vec3 X(U(rng), U(rng), U(rng));
    s.kps[7].push_back(s.K.project(s.cams[0].toCamera(X)));
    s.kps[8].push_back(s.K.project(s.cams[1].toCamera(X)));
    island.matches.emplace_back(k, k);
  }
  std::vector<VerifiedPair> pairs = s.pairs;
  pairs.push_back(island);
  IncrementalOptions o;
  o.min_track_length = 2;
  const Reconstruction plain = IncrementalMapper(s.kps, s.pairs, s.K, o, {}, {}).run();
  ASSERT_EQ(std::count(plain.registered.begin(), plain.registered.end(), 1), 6);
  const Reconstruction r = IncrementalMapper(s.kps, pairs, s.K, o, {}, {}).run();
  EXPECT_EQ(r.model_restarts, 1);
  EXPECT_EQ(r.initial_pair, plain.initial_pair);
  EXPECT_EQ(r.registered, plain.registered);
  EXPECT_FALSE(r.registered[7] || r.registered[8]);
  EXPECT_FALSE(r.failure[7].empty());
  const Reconstruction alone = IncrementalMapper(s.kps, {island}, s.K, o, {}, {}).run();
  EXPECT_EQ(alone.model_restarts, 1);
  EXPECT_EQ(std::count(alone.registered.begin(), alone.registered.end(), 1), 0);
  for (const std::string& f : alone.failure) EXPECT_NE(f.find("after 1 initial pairs whose model registered no third image"), std::string::npos) << f;
}

// The global adjustments' schedule: every global_ba_every images while that is at least the
// growth the model must have made (growth 1.1: every 5 images up to 50), then each time the
// model has grown by global_ba_growth (a tenth): 27 adjustments over 300 images instead of 59,
// the registered counts at which they fall written out; growth 1 (the default) is every 5 images throughout.
TEST(IncrementalMapper, GlobalAdjustmentsFollowTheModelsGrowth) {
  auto schedule = [](const IncrementalOptions& o, int images) {
    std::vector<int> at;
    int since = 0, last = 2;  // the initial pair is adjusted as it is made
    for (int registered = 3; registered <= images; ++registered)
      if (o.globalAdjustmentDue(++since, registered, last)) {
        at.push_back(registered);
        since = 0;
        last = registered;
      }
    return at;
  };
  IncrementalOptions o;
  o.global_ba_growth = 1.1;
  EXPECT_EQ(schedule(o, 300),
            (std::vector<int>{7, 12, 17, 22, 27, 32, 37, 42, 47, 52, 58, 64, 71, 79, 87, 96, 106, 117, 129, 142, 157, 173, 191, 211, 233, 257, 283}));
  EXPECT_EQ(schedule(o, 40), (std::vector<int>{7, 12, 17, 22, 27, 32, 37}));  // the rings, Strecha, the courtyard: as growth 1
  o.global_ba_growth = IncrementalOptions().global_ba_growth;
  EXPECT_EQ(o.global_ba_growth, 1.0) << "the default (docs/pipelines.md: measured)";
  const std::vector<int> every5 = schedule(o, 300);
  ASSERT_EQ(every5.size(), 59u);
  EXPECT_EQ(every5.back(), 297);

  // The mapper keeps to it: on the arc's six images, after every image with growth 1, none with a
  // growth no model makes; the initial pair's before and the final refinement's three after either.
  const ArcScene s(0.0);
  o.global_ba_every = 1;
  const Reconstruction each = IncrementalMapper(s.kps, s.pairs, s.K, o, {}, {}).run();
  ASSERT_EQ(std::count(each.registered.begin(), each.registered.end(), 1), 6);
  EXPECT_EQ(each.global_bas, 1 + 4 + 3) << "the initial pair's, one after each of the four images, the final three";
  o.global_ba_growth = 100;
  const Reconstruction once = IncrementalMapper(s.kps, s.pairs, s.K, o, {}, {}).run();
  ASSERT_EQ(std::count(once.registered.begin(), once.registered.end(), 1), 6);
  EXPECT_EQ(once.global_bas, 1 + 3) << "the initial pair's and the final three";
}

}  // namespace
}  // namespace bench
