// bench features-compare: in-house SURF against OpenCV's SIFT (and COLMAP's, read from its
// database) on the same image pairs — time per image, keypoints, ratio-test matches and matches
// that survive geometric verification, and against the truth where there is one.
#include <opencv2/features2d.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <optional>

#include "datasets/images.h"
#include "datasets/loaders/registry.h"
#include "pipelines/colmap/colmap_database.h"
#include "pipelines/pipeline.h"
#include "src/cli/args.h"
#include "src/cli/commands.h"
#include "src/cli/help.h"
#include "src/features/matching.h"
#include "src/features/opencv_sift.h"
#include "src/features/patch_refine.h"
#include "src/features/surf.h"
#include "src/sfm/two_view.h"
#include "src/util/params.h"

namespace bench {
namespace {

struct Tally {
  double seconds = 0;
  std::size_t keypoints = 0, matches = 0, verified = 0;
};

// Against the ground truth (a dataset with depth and poses, as the synthetic scenes): a match's
// keypoint in image a, lifted with a's depth there and moved by the true relative pose, lands
// this far (px) from its partner in b; < 0 where the depth is missing or not smooth (an edge).
double truthError(const cv::Mat& depth_a, const Pose& a_to_world, const Pose& b_to_world, const Intrinsics& K, cv::Point2f pa, cv::Point2f pb,
                  cv::Point2d* projected = nullptr) {
  const int x0 = static_cast<int>(std::floor(pa.x)), y0 = static_cast<int>(std::floor(pa.y));
  if (depth_a.empty() || x0 < 0 || y0 < 0 || x0 + 1 >= depth_a.cols || y0 + 1 >= depth_a.rows) return -1;
  const float z00 = depth_a.at<float>(y0, x0), z01 = depth_a.at<float>(y0, x0 + 1), z10 = depth_a.at<float>(y0 + 1, x0),
              z11 = depth_a.at<float>(y0 + 1, x0 + 1);
  const float lo = std::min({z00, z01, z10, z11}), hi = std::max({z00, z01, z10, z11});
  if (!(lo > 0) || hi > 1.02f * lo) return -1;
  const double fx = pa.x - x0, fy = pa.y - y0;
  const double z = (1 - fy) * ((1 - fx) * z00 + fx * z01) + fy * ((1 - fx) * z10 + fx * z11);
  const Vec3 Xa(z * (pa.x - K.cx) / K.fx, z * (pa.y - K.cy) / K.fy, z);
  const Pose b_from_a = b_to_world.inverse() * a_to_world;
  const Vec3 Xb = b_from_a.block<3, 3>(0, 0) * Xa + b_from_a.block<3, 1>(0, 3);
  if (!(Xb.z() > 0)) return -1;
  if (projected) *projected = {K.fx * Xb.x() / Xb.z() + K.cx, K.fy * Xb.y() / Xb.z() + K.cy};
  return std::hypot(K.fx * Xb.x() / Xb.z() + K.cx - pb.x, K.fy * Xb.y() / Xb.z() + K.cy - pb.y);
}

// Of the matches with a ground-truth error, those within 3 px (the others are wrong matches).
// The keypoint of b nearest to p among those of a scale within 30 % of sigma: how far the
// detector's own repeatability allows a match to be (the matched partner may be another one).
double nearestOfScale(const std::vector<cv::Point2f>& pts, const std::vector<double>& sigmas, cv::Point2d p, double sigma) {
  double best = 1e9;
  for (std::size_t i = 0; i < pts.size(); ++i) {
    const double dx = pts[i].x - p.x, dy = pts[i].y - p.y;
    if (std::abs(dx) > 3 || std::abs(dy) > 3 || sigmas[i] > 1.3 * sigma || sigmas[i] * 1.3 < sigma) continue;
    best = std::min(best, std::hypot(dx, dy));
  }
  return best;
}

// By the keypoint's scale (sigma, px) in the first image: where the error comes from.
struct TruthTally {
  std::vector<double> err;
  std::vector<std::vector<double>> by_scale = std::vector<std::vector<double>>(4);
  std::size_t checked = 0, wrong[4] = {0, 0, 0, 0};  // wrong: 3 px or more from the truth, by scale
  void add(double e, double sigma) {
    if (e < 0) return;
    ++checked;
    const int bin = sigma < 2 ? 0 : sigma < 4 ? 1 : sigma < 8 ? 2 : 3;
    if (e >= 3) {
      ++wrong[bin];
      return;
    }
    err.push_back(e);
    by_scale[static_cast<std::size_t>(bin)].push_back(e);
  }
  static std::string summary(std::vector<double> v) {
    if (v.empty()) return "-";
    std::sort(v.begin(), v.end());
    double ss = 0;
    for (double e : v) ss += e * e;
    char b[96];
    std::snprintf(b, sizeof b, "%6zu: median %.3f, rms %.3f, 90%% %.3f px", v.size(), v[v.size() / 2], std::sqrt(ss / static_cast<double>(v.size())),
                  v[v.size() * 9 / 10]);
    return b;
  }
  std::string text() const {
    if (err.empty()) return "no match with depth";
    std::string s = std::to_string(checked) + " with depth, within 3 px " + summary(err) + "\n";
    const char* bins[] = {"sigma < 2", "sigma 2-4", "sigma 4-8", "sigma >= 8"};
    for (int i = 0; i < 4; ++i) {
      const std::vector<double>& v = by_scale[static_cast<std::size_t>(i)];
      char w[48] = "";
      if (!v.empty() || wrong[i])
        std::snprintf(w, sizeof w, "; %zu wrong (%.1f %%)", wrong[i],
                      100.0 * static_cast<double>(wrong[i]) / static_cast<double>(v.size() + wrong[i]));
      s += std::string("      ") + bins[i] + std::string(12 - std::strlen(bins[i]), ' ') + summary(v) + w + "\n";
    }
    return s;
  }
};

int verifiedCount(const std::vector<cv::Point2f>& a, const std::vector<cv::Point2f>& b, const Intrinsics& K) {
  const TwoViewResult r = verifyTwoView(a, b, K, 1.0, 1, false);
  return r.ok ? static_cast<int>(r.inliers.size()) : 0;
}

// One image's keypoints from a detector with float descriptors (OpenCV's SIFT, COLMAP's): position,
// scale (sigma, px) and one descriptor row each.
struct DescribedImage {
  std::vector<cv::Point2f> points;
  std::vector<double> sigmas;
  cv::Mat descriptors;  // CV_32F
};

// The consecutive pair (a, b): ratio-test matches by FLANN, their verified count, and against the
// truth (when there is depth) their error and the repeatability of the detector, by scale.
void tallyPair(const DescribedImage& a, const DescribedImage& b, double ratio, const cv::Mat& depth, const Frame& fa, const Frame& fb,
               const Intrinsics& K, Tally& tally, TruthTally& truth, TruthTally& near) {
  cv::FlannBasedMatcher flann;
  std::vector<std::vector<cv::DMatch>> knn;
  if (!a.descriptors.empty() && !b.descriptors.empty()) flann.knnMatch(a.descriptors, b.descriptors, knn, 2);
  std::vector<cv::Point2f> qa, qb;
  std::vector<double> qsigma;
  for (const auto& v : knn)
    if (v.size() == 2 && v[0].distance < ratio * v[1].distance) {
      qsigma.push_back(a.sigmas[static_cast<std::size_t>(v[0].queryIdx)]);
      qa.push_back(a.points[static_cast<std::size_t>(v[0].queryIdx)]);
      qb.push_back(b.points[static_cast<std::size_t>(v[0].trainIdx)]);
    }
  tally.matches += qa.size();
  if (!depth.empty() && fa.gt && fb.gt)
    for (std::size_t k = 0; k < qa.size(); ++k) {
      cv::Point2d proj;
      const double e = truthError(depth, *fa.gt, *fb.gt, K, qa[k], qb[k], &proj);
      truth.add(e, qsigma[k]);
      if (e >= 0) near.add(nearestOfScale(b.points, b.sigmas, proj, qsigma[k]), qsigma[k]);
    }
  tally.verified += static_cast<std::size_t>(verifiedCount(qa, qb, K));
}

}  // namespace

int cmdFeatures(int argc, char** argv) {
  if (printHelp(argc, argv, "features-compare")) return 0;
  const Args a(argc, argv, 2, {"patch-refine"},
               {"type", "path", "resize", "pairs", "gap", "max-keypoints", "surf-refine", "colmap-database", "sift-keep", "patch-half",
                "patch-extent", "patch-ncc", "patch-tol", "surf"});
  DatasetSpec spec;
  spec.name = "features";
  spec.type = a.text("type", "strecha");
  spec.path = a.text("path", "");
  spec.resize = a.number("resize", 1.0);
  const Dataset d = loadDataset(spec);
  // Pairs (i, i + gap): gap 1, consecutive images; wider gaps, wider baselines (a loop's views).
  const int gap = static_cast<int>(a.integer("gap", 1, 1, 100000));
  if (static_cast<int>(d.frames.size()) <= gap)
    throw Error("--gap " + std::to_string(gap) + ": the dataset has " + std::to_string(d.frames.size()) + " images");
  const int pairs = std::min(static_cast<int>(a.integer("pairs", 5, 1, 100000)), static_cast<int>(d.frames.size()) - gap);
  const int cap = static_cast<int>(a.integer("max-keypoints", 4000, 1, 10000000));
  const Intrinsics K = d.K;
  SurfOptions so;
  so.hessian_threshold = 10;
  so.max_keypoints = cap;
  const std::string refine = a.text("surf-refine", "none");
  if (refine != "none" && refine != "iterate") throw Error("--surf-refine: none or iterate, not '" + refine + "'");
  so.refine_location = refine == "iterate";
  // --surf KEY=VALUE,...: any of the detector's options (its table, as a config's sfm params).
  if (a.has("surf")) {
    nlohmann::json given = nlohmann::json::object();
    for (const std::string& kv : splitFields(a.text("surf", ""), true)) {
      const std::size_t eq = kv.find('=');
      if (eq == std::string::npos) throw Error("--surf takes KEY=VALUE,..., not '" + clip(kv) + "'");
      const std::string v = kv.substr(eq + 1);
      long long i = 0;
      double x = 0;
      given[kv.substr(0, eq)] = v == "true"         ? nlohmann::json(true)
                                : v == "false"      ? nlohmann::json(false)
                                : parseLong(v, i)   ? nlohmann::json(i)
                                : parseDouble(v, x) ? nlohmann::json(x)
                                                    : nlohmann::json(v);
    }
    Params p(given, "--surf");
    SurfOptions::table().read(p, so);
    p.finish();
    so.validate();
  }
  MatchOptions mo;
  // Which of OpenCV's SIFT keypoints the cap keeps: its strongest (OpenCV's own cap), or the largest
  // (COLMAP's choice; the sfm pipeline's keep: largest).
  const std::string keep = a.text("sift-keep", "strongest");
  if (keep != "strongest" && keep != "largest") throw Error("--sift-keep: strongest or largest, not '" + keep + "'");
  // --patch-refine: each SURF match's keypoint in b also aligned to its partner in a by its pixels
  // (the sfm pipeline's refine_keypoints), and the aligned matches measured against the truth.
  const bool patch = a.flag("patch-refine");
  PatchRefineOptions po;
  po.half = static_cast<int>(a.integer("patch-half", po.half, 1, 50));
  po.extent = a.number("patch-extent", po.extent);
  po.min_ncc = a.number("patch-ncc", po.min_ncc);
  po.tolerance = a.number("patch-tol", po.tolerance);
  std::vector<ImagePyramid> pyramids;
  TruthTally patch_truth, patch_before;
  std::size_t patch_tried = 0, patch_ok = 0, patch_why[PatchRefineResult::kWhys] = {};
  auto sift = cv::SIFT::create();  // to describe COLMAP's keypoints
  Tally surf, sf, cm, mx;
  TruthTally surf_truth, sift_truth, surf_near, sift_near, colmap_truth, colmap_near, mixed_truth, mixed_near;
  const bool truth = d.depth_format != DepthFormat::None && !d.frames.empty() && d.frames[0].gt;
  std::vector<SurfFeatures> sfeat;
  std::vector<DescribedImage> sift_img, colmap_img, mixed_img;
  // COLMAP's keypoints and descriptors of the same images, from its database.
  std::optional<ColmapDatabase> db;
  const std::string db_path = a.text("colmap-database", "");
  if (a.has("colmap-database")) db = readColmapDatabase(db_path, true);
  const int images = pairs + gap;
  for (int i = 0; i < images; ++i) {
    const cv::Mat g = loadGray(d, static_cast<std::size_t>(i));
    double t = monotonicSeconds();
    sfeat.push_back(detectSurf(g, so));
    surf.seconds += monotonicSeconds() - t;
    if (patch) pyramids.push_back(buildImagePyramid(g, 6));
    surf.keypoints += sfeat.back().keypoints.size();
    t = monotonicSeconds();
    std::vector<cv::KeyPoint> k;
    DescribedImage img;
    k = detectOpenCvSift(g, cap, keep == "largest", img.descriptors);
    sf.seconds += monotonicSeconds() - t;
    sf.keypoints += k.size();
    for (const cv::KeyPoint& q : k) {
      img.points.push_back(q.pt);
      img.sigmas.push_back(q.size / 2.0);
    }
    sift_img.push_back(std::move(img));
    if (db) {
      // The image by its file name, or by its position (the name the colmap pipeline's workspace gives it).
      const std::filesystem::path file(d.frames[static_cast<std::size_t>(i)].image);
      char position[32];
      std::snprintf(position, sizeof position, "%06d", i);
      const std::string name = file.filename().string(), by_position = position + file.extension().string();
      const auto it = std::find_if(db->images.begin(), db->images.end(), [&](const ColmapDatabaseImage& im) {
        const std::string n = std::filesystem::path(im.name).filename().string();
        return n == name || n == by_position;
      });
      if (it == db->images.end())
        throw Error(db_path + ": no image named " + name + " or " + by_position + " (the database must be of this dataset's images)");
      DescribedImage colmap;
      colmap.descriptors.create(static_cast<int>(it->keypoints.size()), 128, CV_32F);
      for (std::size_t k = 0; k < it->keypoints.size(); ++k) {
        colmap.points.emplace_back(static_cast<float>(it->keypoints[k].x()), static_cast<float>(it->keypoints[k].y()));
        colmap.sigmas.push_back(it->scales[k]);
        for (int c = 0; c < 128; ++c) colmap.descriptors.at<float>(static_cast<int>(k), c) = it->descriptors[128 * k + static_cast<std::size_t>(c)];
      }
      cm.keypoints += colmap.points.size();
      // OpenCV's SIFT descriptor at COLMAP's keypoints (position, scale, orientation): which of
      // the two, keypoints or descriptor, makes COLMAP's matches. (OpenCV's angle runs the other
      // way, in degrees; a mistaken convention would turn every descriptor alike in both images.)
      std::vector<cv::KeyPoint> kps;
      for (std::size_t k = 0; k < it->keypoints.size(); ++k)
        kps.emplace_back(colmap.points[k], static_cast<float>(2 * it->scales[k]),
                         static_cast<float>(std::fmod(360.0 - it->orientations[k] * 180.0 / M_PI, 360.0)));
      DescribedImage mixed;
      sift->compute(g, kps, mixed.descriptors);
      for (const cv::KeyPoint& q : kps) {  // compute() may drop keypoints it cannot describe
        mixed.points.push_back(q.pt);
        mixed.sigmas.push_back(q.size / 2.0);
      }
      mx.keypoints += mixed.points.size();
      mixed_img.push_back(std::move(mixed));
      colmap_img.push_back(std::move(colmap));
    }
  }
  for (int i = 0; i < pairs; ++i) {
    FeatureIndex ia(sfeat[static_cast<std::size_t>(i)], mo), ib(sfeat[static_cast<std::size_t>(i + gap)], mo);
    const auto m = matchFeatures(sfeat[static_cast<std::size_t>(i)], ia, sfeat[static_cast<std::size_t>(i + gap)], ib, mo);
    std::vector<cv::Point2f> pa, pb;
    for (const auto& x : m) {
      pa.emplace_back(sfeat[static_cast<std::size_t>(i)].keypoints[static_cast<std::size_t>(x.a)].x,
                      sfeat[static_cast<std::size_t>(i)].keypoints[static_cast<std::size_t>(x.a)].y);
      pb.emplace_back(sfeat[static_cast<std::size_t>(i + gap)].keypoints[static_cast<std::size_t>(x.b)].x,
                      sfeat[static_cast<std::size_t>(i + gap)].keypoints[static_cast<std::size_t>(x.b)].y);
    }
    surf.matches += m.size();
    const cv::Mat depth = truth ? loadDepth(d, static_cast<std::size_t>(i)) : cv::Mat();
    const Frame &fa = d.frames[static_cast<std::size_t>(i)], &fb = d.frames[static_cast<std::size_t>(i + gap)];
    if (truth && fa.gt && fb.gt)
      for (std::size_t k = 0; k < pa.size(); ++k) {
        cv::Point2d proj;
        const double sigma = sfeat[static_cast<std::size_t>(i)].keypoints[static_cast<std::size_t>(m[k].a)].scale;
        const double e = truthError(depth, *fa.gt, *fb.gt, d.K, pa[k], pb[k], &proj);
        surf_truth.add(e, sigma);
        if (patch && e >= 0) {
          const SurfKeypoint &ka = sfeat[static_cast<std::size_t>(i)].keypoints[static_cast<std::size_t>(m[k].a)],
                             &kb = sfeat[static_cast<std::size_t>(i + gap)].keypoints[static_cast<std::size_t>(m[k].b)];
          ++patch_tried;
          const PatchRefineResult r = refineToReference(pyramids[static_cast<std::size_t>(i)], {ka.x, ka.y, ka.scale, ka.angle},
                                                        pyramids[static_cast<std::size_t>(i + gap)], {kb.x, kb.y, kb.scale, kb.angle}, po);
          ++patch_why[static_cast<int>(r.why)];
          if (r.ok) {
            ++patch_ok;
            patch_before.add(e, sigma);
            patch_truth.add(truthError(depth, *fa.gt, *fb.gt, d.K, pa[k], cv::Point2f(static_cast<float>(r.x), static_cast<float>(r.y))), sigma);
          }
        }
        if (e >= 0) {
          std::vector<cv::Point2f> bp;
          std::vector<double> bs;
          for (const SurfKeypoint& q : sfeat[static_cast<std::size_t>(i + gap)].keypoints) {
            bp.emplace_back(q.x, q.y);
            bs.push_back(q.scale);
          }
          surf_near.add(nearestOfScale(bp, bs, proj, sigma), sigma);
        }
      }
    surf.verified += static_cast<std::size_t>(verifiedCount(pa, pb, K));
    tallyPair(sift_img[static_cast<std::size_t>(i)], sift_img[static_cast<std::size_t>(i + gap)], mo.ratio, depth, fa, fb, d.K, sf, sift_truth,
              sift_near);
    if (!colmap_img.empty()) {
      tallyPair(colmap_img[static_cast<std::size_t>(i)], colmap_img[static_cast<std::size_t>(i + gap)], mo.ratio, depth, fa, fb, d.K, cm,
                colmap_truth, colmap_near);
      tallyPair(mixed_img[static_cast<std::size_t>(i)], mixed_img[static_cast<std::size_t>(i + gap)], mo.ratio, depth, fa, fb, d.K, mx, mixed_truth,
                mixed_near);
    }
  }
  const double imgs = images;
  std::printf("%d images %dx%d, %d pairs (i, i + %d), keypoint cap %d\n", images, d.K.width, d.K.height, pairs, gap, cap);
  std::printf("%-14s %12s %12s %14s %16s\n", "detector", "s / image", "kp / image", "matches/pair", "verified/pair");
  struct Row {
    const char* name;
    const Tally& tally;
    bool detected_here;  // false: COLMAP's keypoints, read from its database: no time of ours to show
  };
  std::vector<Row> rows = {{"surf (ours)", surf, true}, {"sift (opencv)", sf, true}};
  if (!colmap_img.empty()) {
    rows.push_back({"sift (colmap)", cm, false});
    rows.push_back({"opencv@colmap", mx, false});
  }
  for (const Row& r : rows) {
    char time[32] = "  (database)";
    if (r.detected_here) std::snprintf(time, sizeof time, "%12.3f", r.tally.seconds / imgs);
    std::printf("%-14s %s %12.0f %14.0f %16.0f\n", r.name, time, r.tally.keypoints / imgs, static_cast<double>(r.tally.matches) / pairs,
                static_cast<double>(r.tally.verified) / pairs);
  }
  std::printf("ratio surf/sift: time %.2f, verified matches %.2f\n", surf.seconds / sf.seconds,
              static_cast<double>(surf.verified) / std::max<std::size_t>(1, sf.verified));
  if (truth) {
    std::printf("ratio-test matches against the ground truth (depth and poses), pairs (i, i + %d):\n", gap);
    std::printf("surf (ours)    %ssift (opencv)  %s", surf_truth.text().c_str(), sift_truth.text().c_str());
    if (!colmap_img.empty()) std::printf("sift (colmap)  %sopencv@colmap  %s", colmap_truth.text().c_str(), mixed_truth.text().c_str());
    if (patch)
      std::printf("surf matches aligned by their pixels (%zu of %zu: %.1f %%), before %safter         %s", patch_ok, patch_tried,
                  100.0 * static_cast<double>(patch_ok) / static_cast<double>(std::max<std::size_t>(1, patch_tried)), patch_before.text().c_str(),
                  patch_truth.text().c_str());
    if (patch) {
      std::printf("not aligned:");
      for (int w = 1; w < PatchRefineResult::kWhys; ++w)
        std::printf("%s %s %zu", w > 1 ? "," : "", PatchRefineResult::name(static_cast<PatchRefineResult::Why>(w)), patch_why[w]);
      std::printf("\n");
    }
    std::printf("the nearest keypoint of b of a similar scale (repeatability) to the same matches:\n");
    std::printf("surf (ours)    %ssift (opencv)  %s", surf_near.text().c_str(), sift_near.text().c_str());
    if (!colmap_img.empty()) std::printf("sift (colmap)  %sopencv@colmap  %s", colmap_near.text().c_str(), mixed_near.text().c_str());
  }
  return 0;
}

}  // namespace bench
