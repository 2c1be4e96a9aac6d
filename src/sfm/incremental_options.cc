// The incremental mapper's options (src/sfm/incremental_options.h): one row per option,
// in the order of the sfm pipeline's table, which takes them whole; validate() is the table's check.
#include "src/sfm/incremental_options.h"

#include "src/util/option_table.h"

namespace bench {

const OptionTable<IncrementalOptions>& IncrementalOptions::table() {
  using M = IncrementalOptions;
  static const OptionTable<M> t =
      OptionTable<M>()
          .number("reproj_px", &M::reproj_px, 0, kInf, true, "triangulation, PnP and filtering threshold of the reprojection error", "px")
          .number("final_reproj_px", &M::final_reproj_px, 0, kInf, true, "the last adjustments filter observations at this reprojection error", "px")
          .number("min_angle_deg", &M::min_angle_deg, 0, 180, false, "smallest triangulation angle of a new point", "deg")
          .integer("min_track_length", &M::min_track_length, 2, kNoMax,
                   "tracks with fewer features (over all images) are not triangulated (3: what only two images see is left out, as COLMAP's "
                   "triangulator does)")
          .integer("min_pnp_inliers", &M::min_pnp_inliers, 6, kNoMax, "an image is registered with at least this many PnP inliers")
          .integer("global_ba_every", &M::global_ba_every, 1, kNoMax, "images registered between global bundle adjustments")
          .number("global_ba_growth", &M::global_ba_growth, 1, kInf, false,
                  "and a global adjustment waits until the model has grown by this factor since the last one (COLMAP's "
                  "ba_global_images_ratio; 1.1: every global_ba_every images up to 50, then every tenth more, 27 adjustments over 300 "
                  "images instead of 59): 0.66-0.77x the time on 300 video frames, its accuracy within the seeds' spread (docs/pipelines.md); "
                  "1: every global_ba_every images")
          .integer("local_ba_neighbours", &M::local_ba_neighbours, 0, kNoMax,
                   "images adjusted with each newly registered one (local bundle adjustment)")
          .integer("local_ba_iterations", &M::local_ba_iterations, 1, kNoMax, "Levenberg-Marquardt iterations of a local adjustment")
          .number("huber_px", &M::huber_px, 0, kInf, true, "bundle adjustment: scale of the Huber loss (residuals above it count linearly)", "px")
          .boolean("refine_intrinsics", &M::refine_intrinsics, "adjust the focal length and principal point in bundle adjustment")
          .boolean("scale_weighting", &M::scale_weighting, "weight observations by 1 / (keypoint scale / 1.2) in bundle adjustment")
          .boolean(
              "measure_scale_noise", &M::measure_scale_noise,
              "weight observations by their keypoint scale band's reprojection noise, measured after each global adjustment (instead of scale_weighting)")
          .boolean("complete_tracks", &M::complete_tracks, "after each global adjustment, add back the track observations that fit their point")
          .boolean("continue_tracks", &M::continue_tracks,
                   "after each global adjustment, look for each point in the registered images that lack it: an unmatched keypoint near its "
                   "projection with a close descriptor becomes an observation")
          .number("continue_max_distance", &M::continue_max_distance, 0, 2, true, "continue_tracks: the largest descriptor distance accepted")
          .boolean("resolve_ambiguous", &M::resolve_ambiguous,
                   "keep a match component with two features of one image and split it by geometry into points, instead of dropping it")
          .integer("ambiguous_max_per_image", &M::ambiguous_max_per_image, 1, kNoMax,
                   "resolve_ambiguous: a component with more features per image than this (on average) is a chain through repeated texture: dropped")
          .integer("ambiguous_hypotheses", &M::ambiguous_hypotheses, 1, kNoMax,
                   "resolve_ambiguous: two-view hypotheses drawn for each point of a component")
          .number("continue_ratio", &M::continue_ratio, 0, 1, true,
                  "continue_tracks: the closest candidate's descriptor distance at most this share of the next closest's")
          .integer(
              "init_candidates", [](M& m) -> int& { return m.init.candidates; }, 1, kNoMax,
              "initial pair: verified pairs tried at most, most matches first; a pair a homography explains (init_max_homography_ratio of its "
              "matches), or refused for too little baseline (its rays meeting at less than min_angle_deg), is not counted: a video's "
              "nearest frames have the most matches and the least baseline")
          .integer(
              "init_min_matches", [](M& m) -> int& { return m.init.min_matches; }, 0, kNoMax,
              "initial pair: pairs with fewer verified matches are not tried")
          .integer(
              "init_min_inliers", [](M& m) -> int& { return m.init.min_inliers; }, 5, kNoMax,
              "initial pair: inliers of its essential matrix, verified again at init_verify_px")
          .number("init_verify_px", &M::init_verify_px, 0, kInf, false,
                  "initial pair: MSAC threshold of the second verification (0: a quarter of reproj_px)", "px")
          .number(
              "init_max_homography_ratio", [](M& m) -> double& { return m.init.max_homography_ratio; }, 0, kInf, true,
              "initial pair: refused when a homography explains more than this share of the essential matrix's inliers (planar, or little "
              "baseline)")
          .integer(
              "init_min_points", [](M& m) -> int& { return m.init.min_points; }, 1, kNoMax, "initial pair: points it must triangulate")
          .number(
              "init_min_parallax_deg", [](M& m) -> double& { return m.init.min_parallax_deg; }, 0, 90, false,
              "initial pair: the median angle at which its inliers' rays meet must be at least this (COLMAP's init_min_tri_angle, 16 deg); a "
              "pair refused for it is not counted against init_candidates; when no pair has it, it is halved while at least min_angle_deg, "
              "then dropped. 0: none asked; 5 mended two of four 7-Scenes seeds and broke the other two (docs/pipelines.md)",
              "deg")
          .integer("next_min_correspondences", &M::next_min_correspondences, 1, kNoMax,
                   "an image is tried for registration when it sees at least this many triangulated tracks")
          .integer("pnp_iterations", &M::pnp_iterations, 1, kNoMax, "registration: RANSAC iterations of PnP")
          .number("pnp_confidence", &M::pnp_confidence, 0, 1, true, "registration: RANSAC confidence of PnP")
          .integer("global_ba_iterations", &M::global_ba_iterations, 1, kNoMax, "Levenberg-Marquardt iterations of a global adjustment");
  return t;
}

void IncrementalOptions::validate() const { table().check(*this, "sfm: "); }

bool IncrementalOptions::globalAdjustmentDue(int since_last, int registered, int at_last) const {
  return since_last >= global_ba_every && registered >= global_ba_growth * at_last;
}

}  // namespace bench
