// bench features-compare: in-house SURF against OpenCV's SIFT on the same image pairs — time per
// image, keypoints, ratio-test matches and matches that survive geometric verification.
#include <opencv2/features2d.hpp>
#include <opencv2/imgproc.hpp>

#include <cstdio>
#include <cstring>

#include "datasets/loaders/registry.h"
#include "pipelines/pipeline.h"
#include "src/cli/args.h"
#include "src/cli/commands.h"
#include "src/features/matching.h"
#include "src/features/surf.h"
#include "src/sfm/two_view.h"

namespace bench {
namespace {

struct Tally {
  double seconds = 0;
  std::size_t keypoints = 0, matches = 0, verified = 0;
};

int verifiedCount(const std::vector<cv::Point2f>& a, const std::vector<cv::Point2f>& b, const PinholeK& K) {
  const TwoViewResult r = verifyTwoView(a, b, K, 1.0, 1, false);
  return r.ok ? static_cast<int>(r.inliers.size()) : 0;
}

}  // namespace

int cmdFeatures(int argc, char** argv) {
  if (wantsHelp(argc, argv)) {
    std::printf(
        "bench features-compare --type TYPE --path DATASET [--resize F] [--pairs N] [--max-keypoints N]\n\n"
        "Consecutive image pairs of the dataset; prints per-image time, keypoints, ratio-test matches and\n"
        "verified (five-point MSAC, 1 px) matches of the in-house SURF (FLANN) and OpenCV's SIFT (FLANN).\n");
    return 0;
  }
  const Args a(argc, argv, 2, {}, {"type", "path", "resize", "pairs", "max-keypoints"});
  DatasetSpec spec;
  spec.name = "features";
  spec.type = a.text("type", "strecha");
  spec.path = a.text("path", "");
  spec.resize = a.number("resize", 1.0);
  const Dataset d = loadDataset(spec);
  const int pairs = std::min(static_cast<int>(a.integer("pairs", 5, 1, 100000)), static_cast<int>(d.frames.size()) - 1);
  const int cap = static_cast<int>(a.integer("max-keypoints", 4000, 1, 10000000));
  const PinholeK K{d.K.fx, d.K.fy, d.K.cx, d.K.cy};
  SurfOptions so;
  so.hessian_threshold = 10;
  so.max_keypoints = cap;
  MatchOptions mo;
  auto sift = cv::SIFT::create(cap);
  cv::FlannBasedMatcher flann;
  Tally surf, sf;
  std::vector<SurfFeatures> sfeat;
  std::vector<std::vector<cv::KeyPoint>> skp;
  std::vector<cv::Mat> sdesc;
  for (int i = 0; i <= pairs; ++i) {
    const cv::Mat g = loadGray(d, static_cast<std::size_t>(i));
    double t = monotonicSeconds();
    sfeat.push_back(detectSurf(g, so));
    surf.seconds += monotonicSeconds() - t;
    surf.keypoints += sfeat.back().keypoints.size();
    t = monotonicSeconds();
    std::vector<cv::KeyPoint> k;
    cv::Mat desc;
    sift->detectAndCompute(g, cv::noArray(), k, desc);
    sf.seconds += monotonicSeconds() - t;
    sf.keypoints += k.size();
    skp.push_back(k);
    sdesc.push_back(desc);
  }
  for (int i = 0; i < pairs; ++i) {
    FeatureIndex ia(sfeat[static_cast<std::size_t>(i)], mo), ib(sfeat[static_cast<std::size_t>(i + 1)], mo);
    const auto m = matchFeatures(sfeat[static_cast<std::size_t>(i)], ia, sfeat[static_cast<std::size_t>(i + 1)], ib, mo);
    std::vector<cv::Point2f> pa, pb;
    for (const auto& x : m) {
      pa.emplace_back(sfeat[static_cast<std::size_t>(i)].keypoints[static_cast<std::size_t>(x.a)].x,
                      sfeat[static_cast<std::size_t>(i)].keypoints[static_cast<std::size_t>(x.a)].y);
      pb.emplace_back(sfeat[static_cast<std::size_t>(i + 1)].keypoints[static_cast<std::size_t>(x.b)].x,
                      sfeat[static_cast<std::size_t>(i + 1)].keypoints[static_cast<std::size_t>(x.b)].y);
    }
    surf.matches += m.size();
    surf.verified += static_cast<std::size_t>(verifiedCount(pa, pb, K));
    std::vector<std::vector<cv::DMatch>> knn;
    flann.knnMatch(sdesc[static_cast<std::size_t>(i)], sdesc[static_cast<std::size_t>(i + 1)], knn, 2);
    std::vector<cv::Point2f> qa, qb;
    for (const auto& v : knn)
      if (v.size() == 2 && v[0].distance < mo.ratio * v[1].distance) {
        qa.push_back(skp[static_cast<std::size_t>(i)][static_cast<std::size_t>(v[0].queryIdx)].pt);
        qb.push_back(skp[static_cast<std::size_t>(i + 1)][static_cast<std::size_t>(v[0].trainIdx)].pt);
      }
    sf.matches += qa.size();
    sf.verified += static_cast<std::size_t>(verifiedCount(qa, qb, K));
  }
  const double imgs = pairs + 1;
  std::printf("%d images %dx%d, %d consecutive pairs, keypoint cap %d\n", pairs + 1, d.K.width, d.K.height, pairs, cap);
  std::printf("%-14s %12s %12s %14s %16s\n", "detector", "s / image", "kp / image", "matches/pair", "verified/pair");
  for (const auto& [name, t] : {std::pair<const char*, Tally>{"surf (ours)", surf}, {"sift (opencv)", sf}})
    std::printf("%-14s %12.3f %12.0f %14.0f %16.0f\n", name, t.seconds / imgs, t.keypoints / imgs, static_cast<double>(t.matches) / pairs,
                static_cast<double>(t.verified) / pairs);
  std::printf("ratio surf/sift: time %.2f, verified matches %.2f\n", surf.seconds / sf.seconds,
              static_cast<double>(surf.verified) / std::max<std::size_t>(1, sf.verified));
  return 0;
}

}  // namespace bench
