// The incremental mapper's units, each on its own: feature tracks, the initial pair's candidates
// and checks, the choice of the next image (src/sfm/tracks.h, initial_pair.h, next_image.h).
#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <set>
#include <tuple>
#include <string>
#include <vector>

#include "src/sfm/incremental.h"
#include "src/sfm/initial_pair.h"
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

TEST(InitialPair, CandidatesByMatchesCappedAndCutAtTheMinimum) {
  const std::vector<VerifiedPair> pairs = pairsWithMatches({10, 80, 70, 200, 61, 59});
  InitialPairOptions o;  // at least 60 matches, 300 candidates
  EXPECT_EQ(initialPairCandidates(pairs, o), (std::vector<std::size_t>{3, 1, 2, 4}));
  o.candidates = 2;
  EXPECT_EQ(initialPairCandidates(pairs, o), (std::vector<std::size_t>{3, 1}));
  o.candidates = 300;
  o.min_matches = 75;
  EXPECT_EQ(initialPairCandidates(pairs, o), (std::vector<std::size_t>{3, 1}));
  o.min_matches = 201;
  EXPECT_TRUE(initialPairCandidates(pairs, o).empty());
}

TEST(InitialPair, RejectionsSayWhy) {
  InitialPairOptions o;  // 50 inliers, homography at most 0.7 of them
  TwoViewResult tv;
  EXPECT_EQ(initialPairRejection(tv, o), "no essential matrix");
  tv.ok = true;
  tv.inliers.assign(49, 0);
  EXPECT_EQ(initialPairRejection(tv, o), "49 inliers (fewer than 50)");
  tv.inliers.assign(100, 0);
  tv.homography_inliers = 71;
  EXPECT_NE(initialPairRejection(tv, o).find("a homography explains 71 of the 100 inliers"), std::string::npos);
  tv.homography_inliers = 70;
  EXPECT_EQ(initialPairRejection(tv, o), "");
  o.max_homography_ratio = 0.5;
  EXPECT_NE(initialPairRejection(tv, o), "");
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
}

}  // namespace
}  // namespace bench
