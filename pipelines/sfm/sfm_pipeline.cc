#include "pipelines/sfm/sfm_pipeline.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <map>
#include <atomic>
#include <mutex>
#include <opencv2/features2d.hpp>
#include <opencv2/imgproc.hpp>

#include "datasets/images.h"
#include "pipelines/colmap/colmap_database.h"
#include "pipelines/colmap/colmap_pipeline.h"
#include "pipelines/sfm/keypoint_refinement.h"
#include "src/io/colmap_model.h"
#include "src/features/opencv_sift.h"
#include "src/util/error.h"
#include "src/util/parallel.h"

namespace bench {

namespace {

// OpenCV's SIFT in the form the matcher and the mapper take (sigma as the scale, descriptors of
// unit length; no Laplacian sign, so laplacian_gating compares nothing).
// keep "largest": of all keypoints, the max_keypoints of the largest scale (COLMAP's choice);
// otherwise OpenCV's own cap (the strongest).
SurfFeatures detectSift(const cv::Mat& gray, int max_keypoints, const std::string& keep, bool root) {
  cv::Mat desc;
  const std::vector<cv::KeyPoint> kp = detectOpenCvSift(gray, max_keypoints, keep == "largest", desc);
  SurfFeatures f;
  for (const cv::KeyPoint& k : kp) f.keypoints.push_back({k.pt.x, k.pt.y, k.size / 2.0f, static_cast<float>(k.angle * M_PI / 180.0), k.response, 0});
  desc.convertTo(f.descriptors, CV_32F);
  for (int r = 0; r < f.descriptors.rows; ++r) {
    cv::Mat d = f.descriptors.row(r);
    if (root) {  // RootSIFT (Arandjelovic and Zisserman 2012): L2 of these is the Hellinger distance
      cv::normalize(d, d, 1.0, 0.0, cv::NORM_L1);
      cv::sqrt(d, d);
    }
    cv::normalize(d, d);
  }
  return f;
}

}  // namespace

namespace {

// What the mapper is given: keypoints (in the reference camera), the verified pairs, and what the
// outputs need besides.
struct FrontEnd {
  std::vector<std::vector<Eigen::Vector2d>> kps;        // in the reference camera (the dataset's K)
  std::vector<std::vector<Eigen::Vector2d>> kps_image;  // as detected, for the exported model
  std::vector<std::vector<float>> scales;
  std::vector<std::vector<cv::Vec3b>> colors;  // BGR at each keypoint
  std::vector<cv::Mat> descriptors;            // one row a keypoint; empty when the front end has none
  std::vector<VerifiedPair> verified;          // sorted by (a, b)
  std::size_t pairs_matched = 0;
  int guided_pairs = 0, planar_pairs = 0;  // pairs matched again along their lines; left out as planar (guided_skip_planar)
};

// Appends image i's keypoint (x, y) as detected: its colour, and its position in the reference
// camera. An image with intrinsics of its own (another size or camera) has its keypoints mapped
// through its own K^-1 and the reference K: the same rays, so one pinhole model serves every image.
Eigen::Vector2d inReferenceCamera(const Dataset& data, std::size_t i, double x, double y) {
  const Intrinsics& Ki = data.intrinsics(i);
  return {data.K.fx * (x - Ki.cx) / Ki.fx + data.K.cx, data.K.fy * (y - Ki.cy) / Ki.fy + data.K.cy};
}

void addKeypoint(const Dataset& data, std::size_t i, const cv::Mat& color, double x, double y, float scale, FrontEnd& fe) {
  fe.kps_image[i].emplace_back(x, y);
  fe.kps[i].push_back(inReferenceCamera(data, i, x, y));
  fe.scales[i].push_back(scale);
  fe.colors[i].push_back(color.at<cv::Vec3b>(std::clamp(static_cast<int>(std::lround(y)), 0, color.rows - 1),
                                             std::clamp(static_cast<int>(std::lround(x)), 0, color.cols - 1)));
}

void sortByImages(std::vector<VerifiedPair>& pairs) {
  std::sort(pairs.begin(), pairs.end(), [](const VerifiedPair& x, const VerifiedPair& y) { return std::tie(x.a, x.b) < std::tie(y.a, y.b); });
}

void sizeFor(std::size_t n, FrontEnd& fe) {
  fe.kps.resize(n);
  fe.kps_image.resize(n);
  fe.scales.resize(n);
  fe.colors.resize(n);
}

// COLMAP's SIFT keypoints and descriptors (its feature_extractor, read from its database), in
// the form the matcher takes: unit-length float descriptors (COLMAP's are RootSIFT), no
// Laplacian sign.
std::vector<SurfFeatures> colmapFeatures(const SfmOptions& o, const Dataset& data, const RunContext& ctx, PipelineOutput& out) {
  ColmapOptions co;
  co.max_features = o.surf.max_keypoints;
  const ColmapWorkspace ws = prepareColmapWorkspace(data, ctx, co.binary, out);
  runColmapExtraction(ws, data, ctx, co, out);
  const ColmapDatabase db = readColmapDatabase(ws.database, true);
  std::vector<SurfFeatures> feats(data.frames.size());
  for (const ColmapDatabaseImage& im : db.images) {
    const auto it = ws.frame_of.find(im.name);
    if (it == ws.frame_of.end()) throw Error(ws.database + ": image '" + im.name + "' is not a frame of the dataset");
    SurfFeatures& f = feats[it->second];
    f.descriptors.create(static_cast<int>(im.keypoints.size()), 128, CV_32F);
    for (std::size_t k = 0; k < im.keypoints.size(); ++k) {
      f.keypoints.push_back({static_cast<float>(im.keypoints[k].x()), static_cast<float>(im.keypoints[k].y()), im.scales[k], 0, 0, 0});
      cv::Mat row = f.descriptors.row(static_cast<int>(k));
      for (int c = 0; c < 128; ++c) row.at<float>(0, c) = im.descriptors[128 * k + static_cast<std::size_t>(c)];
      cv::normalize(row, row);
    }
  }
  return feats;
}

// refine_keypoints: the tracks' keypoints aligned by their pixels (pipelines/sfm/keypoint_refinement.h);
// the moved positions replace the detected ones for the mapper and the exported model.
void refineKeypoints(const SfmOptions& o, const Dataset& data, const std::vector<cv::Mat>& grays, const std::vector<SurfFeatures>& feats,
                     const RunContext& ctx, FrontEnd& fe, PipelineOutput& out) {
  const double t0 = monotonicSeconds();
  std::vector<std::vector<PatchKeypoint>> kp(feats.size());
  for (std::size_t i = 0; i < feats.size(); ++i)
    for (const SurfKeypoint& k : feats[i].keypoints) kp[i].push_back({k.x, k.y, k.scale, k.angle});
  const KeypointRefinementStats st = refineTrackKeypoints(grays, kp, fe.verified, o.refine, ctx.threads);
  for (std::size_t i = 0; i < kp.size(); ++i)
    for (std::size_t k = 0; k < kp[i].size(); ++k) {
      fe.kps_image[i][k] = {kp[i][k].x, kp[i][k].y};
      fe.kps[i][k] = inReferenceCamera(data, i, kp[i][k].x, kp[i][k].y);
    }
  out.addStage("keypoint_refinement", monotonicSeconds() - t0);
  nlohmann::json failed;
  for (int w = 1; w < PatchRefineResult::kWhys; ++w) failed[PatchRefineResult::name(static_cast<PatchRefineResult::Why>(w))] = st.why[w];
  nlohmann::json k = {{"tracks", st.tracks}, {"features", st.features}, {"aligned", st.aligned}, {"not_aligned", failed}};
  if (st.median_shift_px) k["median_shift_px"] = *st.median_shift_px;  // a median of nothing is not 0
  out.extra["keypoint_refinement"] = k;
  std::fprintf(stderr, "sfm: %zu of %zu track keypoints aligned to their track's reference\n", st.aligned, st.features);
}

// The pair's verified inliers among its correspondences (a[k], b[k]).
std::pair<std::vector<cv::Point2f>, std::vector<cv::Point2f>> inlierPoints(const TwoViewResult& tv, const std::vector<cv::Point2f>& a,
                                                                           const std::vector<cv::Point2f>& b) {
  std::pair<std::vector<cv::Point2f>, std::vector<cv::Point2f>> in;
  for (int idx : tv.inliers) {
    in.first.push_back(a[static_cast<std::size_t>(idx)]);
    in.second.push_back(b[static_cast<std::size_t>(idx)]);
  }
  return in;
}

// guided_matching: a verified pair's keypoints matched again near their epipolar lines; the new
// matches in front of both cameras join the pair (one match per keypoint, the verified first) as
// its weak links (VerifiedPair::weak_from): they extend tracks, never join two of one image.
void addGuidedMatches(const std::vector<SurfFeatures>& feats, const FrontEnd& fe, const Intrinsics& K, const TwoViewResult& tv,
                      const std::vector<cv::Point2f>& a, const std::vector<cv::Point2f>& b, const SfmOptions& o, VerifiedPair& vp) {
  const std::size_t i = static_cast<std::size_t>(vp.a), j = static_cast<std::size_t>(vp.b);
  const auto [ia, ib] = inlierPoints(tv, a, b);  // the verified inliers: they choose the pose's decomposition
  const CameraPose second = poseOfEssential(tv.essential, ia, ib, K);
  vp.weak_from = vp.matches.size();
  std::vector<char> used_a(fe.kps[i].size(), 0), used_b(fe.kps[j].size(), 0);
  for (const auto& [x, y] : vp.matches) used_a[static_cast<std::size_t>(x)] = used_b[static_cast<std::size_t>(y)] = 1;
  for (const FeatureMatch& m : guidedMatches(feats[i], fe.kps[i], feats[j], fe.kps[j], fundamentalOf(tv.essential, K), o.verify_px, o.match)) {
    const std::size_t x = static_cast<std::size_t>(m.a), y = static_cast<std::size_t>(m.b);
    if (used_a[x] || used_b[y] || !inFrontOfBoth(second, K, fe.kps[i][x], fe.kps[j][y])) continue;
    used_a[x] = used_b[y] = 1;
    vp.matches.emplace_back(m.a, m.b);
  }
}

// guided_skip_planar: a homography explains the pair's verified matches (as the initial pair's
// rule: more than init_max_homography_ratio of them), so its essential matrix's lines are not known.
bool planarPair(const TwoViewResult& tv, const std::vector<cv::Point2f>& a, const std::vector<cv::Point2f>& b, const SfmOptions& o) {
  const auto [ia, ib] = inlierPoints(tv, a, b);
  return homographyExplains(homographyInliers(ia, ib, o.verify_px), ia.size(), o.mapping.init);
}

// The baseline's own: SURF (or OpenCV's SIFT), FLANN matching, five-point MSAC verification.
FrontEnd ownFrontEnd(const SfmOptions& o, const Dataset& data, const RunContext& ctx, PipelineOutput& out) {
  const std::size_t n = data.frames.size();
  FrontEnd fe;
  sizeFor(n, fe);
  SurfOptions so = o.surf;
  so.threads = ctx.threads;
  // Features (SURF is parallel inside) and each keypoint's colour.
  double t0 = monotonicSeconds();
  std::vector<SurfFeatures> feats(n);
  std::vector<cv::Mat> grays(o.refine_keypoints ? n : 0);  // kept for the refinement
  if (o.detector == "colmap-features") feats = colmapFeatures(o, data, ctx, out);
  for (std::size_t i = 0; i < n; ++i) {
    const cv::Mat color = loadImage(data, i);
    cv::Mat gray;
    cv::cvtColor(color, gray, cv::COLOR_BGR2GRAY);
    if (o.refine_keypoints) grays[i] = gray;
    if (o.detector == "sift") feats[i] = detectSift(gray, so.max_keypoints, so.keep, o.root_sift);
    if (o.detector == "surf") feats[i] = detectSurf(gray, so);
    for (const SurfKeypoint& k : feats[i].keypoints) addKeypoint(data, i, color, k.x, k.y, k.scale, fe);
    ctx.progress((i + 1) / 3, n);
  }
  out.addStage("features", monotonicSeconds() - t0);

  // Pairs and FLANN matching.
  t0 = monotonicSeconds();
  const bool exhaustive = o.pairs == "exhaustive" || (o.pairs == "auto" && static_cast<int>(n) <= o.exhaustive_max);
  const auto pairs = selectPairs(feats, exhaustive ? PairMode::Exhaustive : PairMode::Sequential, o.window, o.retrieval);
  std::vector<std::unique_ptr<FeatureIndex>> index(n);
  parallelFor(n, ctx.threads, [&](std::size_t b, std::size_t e) {
    for (std::size_t i = b; i < e; ++i) index[i] = std::make_unique<FeatureIndex>(feats[i], o.match);
  });
  std::vector<std::vector<FeatureMatch>> raw(pairs.size());
  parallelFor(pairs.size(), ctx.threads, [&](std::size_t b, std::size_t e) {
    for (std::size_t k = b; k < e; ++k) {
      const auto [i, j] = pairs[k];
      raw[k] = matchFeatures(feats[static_cast<std::size_t>(i)], *index[static_cast<std::size_t>(i)], feats[static_cast<std::size_t>(j)],
                             *index[static_cast<std::size_t>(j)], o.match);
    }
  });
  out.addStage("matching", monotonicSeconds() - t0);
  ctx.progress(n / 2, n);

  // Geometric verification.
  t0 = monotonicSeconds();
  std::mutex mu;
  std::atomic<int> guided_pairs{0}, planar_pairs{0};
  parallelFor(pairs.size(), ctx.threads, [&](std::size_t b, std::size_t e) {
    for (std::size_t k = b; k < e; ++k) {
      if (static_cast<int>(raw[k].size()) < o.min_inliers) continue;
      const auto [i, j] = pairs[k];
      std::vector<cv::Point2f> a, c;
      for (const FeatureMatch& m : raw[k]) {
        const Eigen::Vector2d& p = fe.kps[static_cast<std::size_t>(i)][static_cast<std::size_t>(m.a)];
        const Eigen::Vector2d& q = fe.kps[static_cast<std::size_t>(j)][static_cast<std::size_t>(m.b)];
        a.emplace_back(static_cast<float>(p.x()), static_cast<float>(p.y()));
        c.emplace_back(static_cast<float>(q.x()), static_cast<float>(q.y()));
      }
      const TwoViewResult tv = verifyTwoView(a, c, data.K, o.verify_px, ctx.seed + static_cast<unsigned>(k), false);
      if (!tv.ok || static_cast<int>(tv.inliers.size()) < o.min_inliers) continue;
      VerifiedPair vp{i, j, {}};
      for (int idx : tv.inliers) vp.matches.emplace_back(raw[k][static_cast<std::size_t>(idx)].a, raw[k][static_cast<std::size_t>(idx)].b);
      const bool guide = o.guided_matching && static_cast<double>(tv.inliers.size()) >= o.guided_min_ratio * static_cast<double>(raw[k].size());
      const bool planar = guide && o.guided_skip_planar && planarPair(tv, a, c, o);
      if (guide && !planar) addGuidedMatches(feats, fe, data.K, tv, a, c, o, vp);
      guided_pairs += guide && !planar;
      planar_pairs += planar;
      std::lock_guard<std::mutex> lock(mu);
      fe.verified.push_back(std::move(vp));
    }
  });
  sortByImages(fe.verified);
  fe.guided_pairs = guided_pairs;
  fe.planar_pairs = planar_pairs;
  out.addStage("verification", monotonicSeconds() - t0);
  ctx.progress(2 * n / 3, n);

  if (o.refine_keypoints) refineKeypoints(o, data, grays, feats, ctx, fe, out);

  fe.pairs_matched = pairs.size();
  if (o.mapping.continue_tracks)
    for (const SurfFeatures& f : feats) fe.descriptors.push_back(f.descriptors);
  return fe;
}

// COLMAP's: its SIFT, matcher and geometric verification, read from its database.
FrontEnd colmapFrontEnd(const SfmOptions& o, const Dataset& data, const RunContext& ctx, PipelineOutput& out) {
  ColmapOptions co;
  co.matching =
      o.pairs == "sequential" || (o.pairs == "auto" && static_cast<int>(data.frames.size()) > o.exhaustive_max) ? "sequential" : "exhaustive";
  co.overlap = o.window;
  co.quadratic_overlap = false;
  co.max_features = o.surf.max_keypoints;
  const ColmapWorkspace run = prepareColmapWorkspace(data, ctx, co.binary, out);
  runColmapExtraction(run, data, ctx, co, out);
  runColmapMatching(run, data, ctx, co, out);
  const double t0 = monotonicSeconds();
  const ColmapDatabase db = readColmapDatabase(run.database);
  const std::size_t n = data.frames.size();
  FrontEnd fe;
  sizeFor(n, fe);
  std::map<long, std::size_t> frame_of_id;
  for (const ColmapDatabaseImage& im : db.images) {
    const auto it = run.frame_of.find(im.name);
    if (it == run.frame_of.end()) throw Error(run.database + ": image '" + im.name + "' is not a frame of the dataset");
    const std::size_t i = it->second;
    frame_of_id[im.id] = i;
    const cv::Mat color = loadImage(data, i);
    for (std::size_t k = 0; k < im.keypoints.size(); ++k) addKeypoint(data, i, color, im.keypoints[k].x(), im.keypoints[k].y(), im.scales[k], fe);
  }
  for (const ColmapDatabasePair& p : db.pairs) {
    if (static_cast<int>(p.inliers.size()) < o.min_inliers) continue;
    VerifiedPair vp{static_cast<int>(frame_of_id.at(p.image_a)), static_cast<int>(frame_of_id.at(p.image_b)), p.inliers};
    if (vp.a > vp.b) {
      std::swap(vp.a, vp.b);
      for (auto& [x, y] : vp.matches) std::swap(x, y);
    }
    fe.verified.push_back(std::move(vp));
  }
  sortByImages(fe.verified);
  fe.pairs_matched = db.matched_pairs;
  out.addStage("verification", monotonicSeconds() - t0);  // reading COLMAP's verified pairs
  return fe;
}

// COLMAP's mapper on the front end's keypoints (in the reference camera: one camera serves every
// image) and verified matches; its largest model is the output.
void colmapMapper(const SfmOptions& o, const FrontEnd& fe, const Dataset& data, const RunContext& ctx, PipelineOutput& out) {
  const ColmapWorkspace ws = prepareColmapWorkspace(data, ctx, "colmap", out);
  const double t0 = monotonicSeconds();
  runColmapStep(ws, "database", {ws.binary, "database_creator", "--database_path", ws.database}, out);
  ColmapDatabaseInput in;
  in.K = data.K;
  in.names.resize(data.frames.size());
  for (const auto& [name, i] : ws.frame_of) in.names[i] = name;
  in.keypoints = fe.kps;
  in.scales = fe.scales;
  // COLMAP's matches have no weak links: a guided match there chains tracks as a verified one
  // would, which is what made them weak here (tracks.h). Only the verified matches go in (with
  // them, the small courtyard of tests/test_sfm.cc: ATE 11.3 cm instead of 5.4).
  in.pairs = fe.verified;
  for (VerifiedPair& p : in.pairs) {
    p.matches.resize(p.strongCount());
    p.weak_from = static_cast<std::size_t>(-1);
  }
  writeColmapDatabase(ws.database, in);
  out.stages.back().second = monotonicSeconds() - t0;  // the "database" stage: created and written
  runColmapMapper(ws, ctx, o.mapping.refine_intrinsics, 3, out);
  setLargestColmapModel(ws, data, out);
}

}  // namespace

void runPipeline(const SfmOptions& opts, const Dataset& data, const RunContext& ctx, PipelineOutput& out) {
  const std::size_t n = data.frames.size();
  const FrontEnd fe = opts.detector == "colmap" ? colmapFrontEnd(opts, data, ctx, out) : ownFrontEnd(opts, data, ctx, out);
  if (opts.mapper == "colmap") {
    colmapMapper(opts, fe, data, ctx, out);
    out.extra["pairs_matched"] = fe.pairs_matched;
    out.extra["pairs_verified"] = fe.verified.size();
    ctx.progress(n, n);
    return;
  }
  const auto& kps = fe.kps;
  const auto& kps_image = fe.kps_image;
  const auto& colors = fe.colors;
  const auto& verified = fe.verified;
  const Intrinsics K = data.K;
  double before_mapping = 0;  // the front end's stages
  for (const auto& stage : out.stages) before_mapping += stage.second;

  // Incremental mapping with bundle adjustment.
  IncrementalOptions mo = opts.mapping;
  mo.threads = ctx.threads;
  mo.seed = ctx.seed;
  std::size_t best_pair = 0;
  for (const auto& v : verified) best_pair = std::max(best_pair, v.matches.size());
  std::fprintf(stderr, "sfm: %zu images, %zu pairs matched, %zu verified (largest %zu inliers)\n", n, fe.pairs_matched, verified.size(), best_pair);
  const Reconstruction rec = reconstructIncremental(kps, verified, K, mo, fe.scales, fe.descriptors);
  if (std::none_of(rec.registered.begin(), rec.registered.end(), [](char r) { return r != 0; }))
    throw Error("no image registered: " + (rec.failure.empty() ? std::string("no images") : rec.failure.front()));
  out.addStage("mapping", rec.mapping_s);
  out.addStage("ba", rec.ba_s);

  for (std::size_t i = 0; i < n; ++i) {
    if (rec.registered[i]) {
      out.trajectory.push(data.frames[i].stamp, inverseRigid(makePose(rec.cam_from_world[i].R, rec.cam_from_world[i].t)));
    } else {
      out.notes.push_back("frame " + std::to_string(data.frames[i].id) + ": " + rec.failure[i]);
    }
  }
  PointCloud cloud;
  ColmapModel model;
  // One COLMAP camera for the reference intrinsics (as refined), one more for each image with
  // intrinsics of its own; 2D points as detected in each image.
  model.cameras.push_back({1, "PINHOLE", data.K.width, data.K.height, {rec.K.fx, rec.K.fy, rec.K.cx + 0.5, rec.K.cy + 0.5}});
  std::vector<long> image_id(n, -1);
  for (std::size_t i = 0; i < n; ++i) {
    if (!rec.registered[i]) continue;
    ColmapImage im;
    im.id = static_cast<long>(model.images.size()) + 1;
    im.name = std::filesystem::path(data.frames[i].image).filename().string();
    im.cam_from_world = makePose(rec.cam_from_world[i].R, rec.cam_from_world[i].t);
    im.camera_id = 1;
    if (data.frames[i].K) {
      const Intrinsics& Ki = *data.frames[i].K;
      im.camera_id = static_cast<long>(model.cameras.size()) + 1;
      model.cameras.push_back({im.camera_id, "PINHOLE", Ki.width, Ki.height, {Ki.fx, Ki.fy, Ki.cx + 0.5, Ki.cy + 0.5}});
    }
    for (const auto& k : kps_image[i]) im.points2d.push_back({k.x() + 0.5, k.y() + 0.5});
    im.point3d_ids.assign(kps[i].size(), -1);
    image_id[i] = im.id;
    model.images.push_back(std::move(im));
  }
  std::vector<long> image_slot(n, -1);
  for (std::size_t s = 0; s < model.images.size(); ++s)
    for (std::size_t i = 0; i < n; ++i)
      if (image_id[i] == model.images[s].id) image_slot[i] = static_cast<long>(s);
  for (std::size_t p = 0; p < rec.points.size(); ++p) {
    const auto& first = rec.point_obs[p].front();
    const cv::Vec3b bgr = colors[static_cast<std::size_t>(first.first)][static_cast<std::size_t>(first.second)];
    cloud.points.emplace_back(rec.points[p].cast<float>());
    cloud.colors.push_back({bgr[2], bgr[1], bgr[0]});
    ColmapPoint cp;
    cp.id = static_cast<long>(p) + 1;
    cp.xyz = rec.points[p];
    cp.rgb = {bgr[2], bgr[1], bgr[0]};
    for (const auto& [img, kp] : rec.point_obs[p]) {
      cp.track.emplace_back(image_id[static_cast<std::size_t>(img)], kp);
      model.images[static_cast<std::size_t>(image_slot[static_cast<std::size_t>(img)])].point3d_ids[static_cast<std::size_t>(kp)] = cp.id;
    }
    model.points.push_back(std::move(cp));
  }
  if (!out.trajectory.empty()) writeColmapModel((std::filesystem::path(ctx.work_dir) / "model").string(), model);
  out.cloud = std::move(cloud);
  std::size_t total_kp = 0;
  for (const auto& k : kps) total_kp += k.size();
  out.extra["keypoints_mean"] = static_cast<double>(total_kp) / static_cast<double>(n);
  out.extra["pairs_matched"] = fe.pairs_matched;
  out.extra["pairs_verified"] = verified.size();
  if (opts.guided_matching) out.extra["pairs_guided"] = fe.guided_pairs;
  if (opts.guided_matching && opts.guided_skip_planar) out.extra["pairs_planar_unguided"] = fe.planar_pairs;
  out.extra["registered_images"] = out.trajectory.size();
  out.extra["points3d"] = rec.points.size();
  out.extra["observations"] = rec.observations;
  out.extra["track_features"] = rec.track_features;
  out.extra["global_bundle_adjustments"] = rec.global_bas;
  out.extra["retriangulated_tracks"] = rec.retriangulated;
  if (!rec.initial_pair.empty()) {
    // "images": positions in this run's frames; "frames": the dataset's own frame numbers (a
    // frame range or a stride makes them differ).
    std::vector<std::size_t> frames;
    for (int i : rec.initial_pair) frames.push_back(data.frames[static_cast<std::size_t>(i)].id);
    out.extra["initial_pair"] = {{"images", rec.initial_pair},
                                 {"frames", frames},
                                 {"median_parallax_deg", rec.initial_parallax_deg},
                                 {"parallax_relaxations", rec.parallax_relaxations}};
  }
  out.extra["initial_pair_relaxations"] = rec.init_relaxations;
  out.extra["model_restarts"] = rec.model_restarts;
  out.extra["completed_observations"] = rec.completed;
  if (!rec.scale_band_sigma.empty()) out.extra["scale_band_sigma"] = rec.scale_band_sigma;
  out.extra["ambiguous_tracks"] = rec.ambiguous_tracks;
  if (opts.mapping.continue_tracks) out.extra["continued_observations"] = rec.continued;
  if (opts.mapping.resolve_ambiguous) out.extra["resolved_points"] = rec.resolved_points;
  // Cumulative time per registered camera (the comparison paper's Figure 17), from the run's start.
  nlohmann::json reg = nlohmann::json::array();
  for (double t : rec.registration_s) reg.push_back(before_mapping + t);
  out.extra["registration_s"] = reg;
  ctx.progress(n, n);
}

}  // namespace bench
