#pragma once
// What a config may set of the incremental mapper (src/sfm/incremental.h) and its initial pair
// (initial_pair.h): the options structs with their tables, light (no OpenCV, no Ceres), so that
// config checks and planning run without the numerics they configure.

namespace bench {

template <class T>
class OptionTable;

struct InitialPairOptions {
  int candidates = 300;               // pairs verified again at most, most matches first (those a homography explains are skipped)
  int min_matches = 60;               // pairs with fewer verified matches are not tried
  int min_inliers = 50;               // inliers of the pair's essential matrix, verified again
  double max_homography_ratio = 0.7;  // homography inliers / essential inliers above it: too planar, or too little baseline
  int min_points = 30;                // points the pair must triangulate
  double min_parallax_deg = 0;        // the median angle at which its inliers' rays meet (COLMAP: init_min_tri_angle, 16 deg)
};

struct IncrementalOptions {
  double reproj_px = 4.0;        // triangulation, PnP and filtering threshold
  double final_reproj_px = 2.0;  // the last adjustments filter observations at this threshold
  double min_angle_deg = 1.5;    // triangulation angle of a new point
  int min_track_length = 2;      // tracks of fewer features (in all images) are not triangulated
  int min_pnp_inliers = 20;
  InitialPairOptions init;
  double init_verify_px = 0;         // MSAC threshold of the initial pair's verification (0: a quarter of reproj_px)
  int next_min_correspondences = 6;  // an image is tried when it sees at least this many triangulated tracks
  int pnp_iterations = 1000;         // RANSAC iterations of an image's registration
  double pnp_confidence = 0.999;     // RANSAC confidence of an image's registration
  int global_ba_iterations = 50;     // Levenberg-Marquardt iterations of a global adjustment
  int local_ba_neighbours = 8;
  int local_ba_iterations = 50;  // Levenberg-Marquardt iterations of a local adjustment (global ones: 50)
  int global_ba_every = 5;       // images registered between global adjustments
  double global_ba_growth = 1;   // and the model grown by this factor since the last one (COLMAP's ba_global_images_ratio)
  double huber_px = 1.0;         // bundle adjustment: the Huber loss's scale (quadratic below it)
  bool refine_intrinsics = false;
  bool scale_weighting = false;  // weight observations by 1 / (keypoint scale / 1.2) in adjustment
  // After each global adjustment, each keypoint scale band's (half octaves) reprojection noise
  // measured from the points' observations, relative to all; later adjustments weight by it
  // (instead of scale_weighting's model).
  bool measure_scale_noise = false;
  bool complete_tracks = false;  // add back track observations that fit the point after each global adjustment (measured neutral on Strecha)
  // Keep a match component that holds two features of one image and find its points by their
  // geometry (the largest subsets, one feature per image, that one 3D point explains) instead of
  // dropping it.
  bool resolve_ambiguous = false;
  int ambiguous_max_per_image = 3;  // a component with more features per image (on average) is dropped all the same
  int ambiguous_hypotheses = 64;    // two-view hypotheses drawn per point of an ambiguous component
  // Track continuation by projection (needs the descriptors): after each global adjustment, each
  // point is looked for in the registered images that have no observation of it — a keypoint
  // within the reprojection threshold of where the point projects, never matched to anything,
  // whose descriptor is the closest there to the point's own (within continue_max_distance, and
  // clearly closer than the next candidate) becomes an observation.
  bool continue_tracks = false;
  double continue_max_distance = 0.3;  // descriptor distance (unit-length descriptors)
  double continue_ratio = 0.8;         // the closest candidate's distance at most this share of the next one's
  int threads = 1;
  unsigned seed = 1;
  // Every option, once (key, range, doc: the sfm pipeline's `params:` include them whole), in
  // src/sfm/incremental_options.cc; validate() is its check (OptionError naming the key).
  static const OptionTable<IncrementalOptions>& table();
  void validate() const;
  // Whether a global adjustment is due: `since_last` images registered since the last one, which
  // was made at `at_last` registered images; `registered` now (the initial pair included).
  bool globalAdjustmentDue(int since_last, int registered, int at_last) const;
};

}  // namespace bench
