#include "pipelines/sfm/sfm_options.h"

#include <algorithm>
#include <stdexcept>
#include <vector>

#include "src/util/option_table.h"

namespace bench {

// The measured best across the scene kinds (docs/pipelines.md, "One default for every scene kind":
// v9 over 3 seeds on the rings, the corridor, the courtyard, 7-Scenes and Herz-Jesus, the only
// setting that registered every view of every kind in every seed). The structs' own defaults are
// the numerics' neutral values; these are the pipeline's.
SfmOptions SfmOptions::defaults() {
  SfmOptions o;
  o.surf.hessian_threshold = 10.0;
  o.surf.max_keypoints = 12000;
  o.surf.octaves = 3;
  o.surf.upsample = "auto";
  o.match.ratio = 0.8;
  o.match.mutual = true;
  o.match.checks = 32;
  o.verify_px = 4.0;
  o.min_inliers = 15;
  o.guided_matching = true;
  o.refine_keypoints = true;
  o.mapping.min_track_length = 3;
  o.mapping.local_ba_iterations = 10;
  o.mapping.huber_px = 0.25;
  return o;
}

const OptionTable<SfmOptions>& SfmOptions::table() {
  using O = SfmOptions;
  static const OptionTable<O> t =
      OptionTable<O>()
          .choice("detector", &O::detector, {"surf", "sift", "colmap-features", "colmap"},
                  "features: the in-house SURF; or, as experiments that tell the features' and the front end's share of the error from the "
                  "mapper's: OpenCV's SIFT, COLMAP's SIFT (colmap-features: its keypoints and descriptors, then this matching and "
                  "verification), or COLMAP's whole front end (colmap: its SIFT, matching and verification, read from its database; "
                  "max_keypoints, pairs, window and min_inliers apply)")
          .boolean("root_sift", &O::root_sift,
                   "detector: sift: RootSIFT descriptors (L1-normalised and square-rooted, so that their distance is the Hellinger "
                   "distance; COLMAP's SIFT's)")
          .choice("mapper", &O::mapper, {"bench", "colmap"},
                  "the incremental mapper: this baseline's, or COLMAP's (`colmap mapper` on a database of this front end's keypoints and verified "
                  "matches; of the mapper's options only refine_intrinsics applies): an experiment, the mapper's share of the error")
          .include(SurfOptions::table(), &O::surf,
                   {"hessian_threshold", "max_keypoints", "keep", "octaves", "extended", "upright", "refine_location", "upsample"})
          .include(MatchOptions::table(), &O::match, {"ratio", "mutual", "laplacian_gating", "trees", "checks"})
          .choice("pairs", &O::pairs, {"auto", "exhaustive", "sequential"},
                  "image pairs matched: all, or each with its next `window` (auto: exhaustive up to `exhaustive_max` images)")
          .integer("window", &O::window, 1, kNoMax, "sequential: following images each image is matched with")
          .integer("retrieval", &O::retrieval, 0, kNoMax,
                   "sequential: extra pairs per image beyond the window, the most similar by a descriptor statistic (loops, and "
                   "longer baselines across a weakly textured stretch; 5 mends 7-Scenes 0-299's failing seeds but loses 300-599 by 16 % "
                   "and, with its loops, the synthetic room: docs/pipelines.md)")
          .integer("exhaustive_max", &O::exhaustive_max, 0, kNoMax, "auto: exhaustive matching up to this many images")
          .number("verify_px", &O::verify_px, 0, kInf, true, "MSAC inlier threshold of the essential matrix in verification", "px")
          .integer("min_inliers", &O::min_inliers, 8, kNoMax, "a pair with fewer verified matches is dropped")
          .boolean("guided_matching", &O::guided_matching,
                   "after a pair's verification, match its keypoints again among those within verify_px of their epipolar lines (ratio "
                   "test and mutual check among them; in front of both cameras): the true matches a whole-image ratio test lost")
          .number("guided_min_ratio", &O::guided_min_ratio, 0, 1, false,
                  "guided matching only for a pair whose verified geometry explains at least this share of its ratio-test matches: "
                  "guided along a chance geometry (a pair that shares nothing, a tenth or so of its matches fitting by chance) it "
                  "would add a wrong match for every keypoint near a wrong line (measured on the ring: true pairs 0.4-0.65, pairs "
                  "that share nothing 0.1-0.2)")
          .boolean("guided_skip_planar", &O::guided_skip_planar,
                   "no guided matching for a pair a homography explains (more than init_max_homography_ratio of its verified matches): "
                   "too little baseline (or one plane) for its epipolar lines to be known; on Castle-simu half the guided matches "
                   "lay over 2 px from the true lines (docs/pipelines.md)")
          .boolean("refine_keypoints", &O::refine_keypoints,
                   "after verification, move every keypoint of a track to where the image around it aligns with the image around the "
                   "track's reference keypoint (affine Lucas-Kanade with gain and bias on an image pyramid; a keypoint that does not "
                   "align stays as detected)")
          .number(
              "refine_extent", [](O& o) -> double& { return o.refine.extent; }, 0.5, 20, false,
              "refine_keypoints: the patch's half-width in the reference keypoint's scales (sigma)")
          .number(
              "refine_min_ncc", [](O& o) -> double& { return o.refine.min_ncc; }, -1, 1, false,
              "refine_keypoints: the normalised cross-correlation an aligned patch must reach with the reference's")
          .number(
              "refine_max_shift", [](O& o) -> double& { return o.refine.max_shift; }, 0, 10, false,
              "refine_keypoints: the farthest a keypoint may move, in its scales (at least 1.5 px)")
          .part(&O::mapping, IncrementalOptions::table());
  return t;
}

SfmOptions SfmOptions::parse(Params& p) {
  SfmOptions o = defaults();
  table().read(p, o);
  // SIFT has its own detector and no Laplacian sign; COLMAP's front end has its own matching and
  // verification and no descriptors here: these would be read and mean nothing.
  if (o.detector != "surf")
    for (const char* key : {"hessian_threshold", "octaves", "extended", "upright", "refine_location", "upsample", "laplacian_gating"})
      if (p.has(key)) p.fail(key, std::string(key) + " is an option of the SURF detector: with detector: " + o.detector + " it means nothing");
  if (o.detector != "sift" && o.root_sift) p.fail("root_sift", "root_sift: true is an option of detector: sift (COLMAP's SIFT is RootSIFT already)");
  if (p.has("keep") && o.surf.max_keypoints == 0)
    p.fail("keep", "keep chooses the keypoints max_keypoints keeps: with max_keypoints: 0 every keypoint is kept");
  if ((o.detector == "colmap" || o.detector == "colmap-features") && p.has("keep"))
    p.fail("keep", "keep is an option of the baseline's detectors: COLMAP's SIFT keeps its largest features itself");
  if (o.detector == "colmap")
    for (const char* key : {"ratio", "mutual", "trees", "checks", "retrieval", "verify_px", "continue_tracks", "refine_keypoints"})
      if (p.has(key)) p.fail(key, std::string(key) + " is an option of the baseline's own matching: with detector: colmap it means nothing");
  if (!o.refine_keypoints)
    for (const char* key : {"refine_extent", "refine_min_ncc", "refine_max_shift"})
      if (p.has(key)) p.fail(key, std::string(key) + " is an option of refine_keypoints: without refine_keypoints: true it means nothing");
  if (o.mapper == "colmap") {
    if (o.detector == "colmap") p.fail("mapper", "detector: colmap with mapper: colmap is COLMAP itself: use a pipeline of type colmap");
    // The table's rows from reproj_px on are the mapper's.
    const std::vector<std::string> keys = table().keys();
    for (auto k = std::find(keys.begin(), keys.end(), "reproj_px"); k != keys.end(); ++k)
      if (*k != "refine_intrinsics" && p.has(*k)) p.fail(*k, *k + " is an option of the baseline's mapper: with mapper: colmap it means nothing");
  }
  try {
    o.surf.validate();
    o.match.validate();
    o.mapping.validate();
  } catch (const std::invalid_argument& e) {
    p.failCheck(e);
  }
  return o;
}

std::string unmetRequirementOf(const SfmOptions& opts, const Dataset& data) {
  if (data.frames.size() < 2) return "dataset '" + data.name + "' has fewer than two frames: the SfM baseline needs at least two images";
  if ((opts.detector == "colmap" || opts.detector == "colmap-features") && data.perFrameIntrinsics())
    return "dataset '" + data.name + "' has images with intrinsics of their own; detector: " + opts.detector + " passes one known camera to COLMAP";
  return "";
}

}  // namespace bench
