#pragma once
// What a config may set of the features (SURF, matching, patch refinement): the options structs
// with their tables, light (no OpenCV), so that config checks and planning run without the
// numerics they configure (src/features/surf.h, matching.h, patch_refine.h).
#include <string>

namespace bench {

template <class T>
class OptionTable;

struct SurfOptions {
  double hessian_threshold = 100.0;  // on det(H) of the area-normalised responses, intensities 0..255
  int octaves = 4;
  int intervals = 4;      // filter sizes per octave (the middle ones are searched)
  int init_step = 1;      // sampling step of the first octave (pixels)
  bool extended = false;  // 128-dimensional descriptor
  bool upright = false;   // no orientation (U-SURF)
  int max_keypoints = 0;  // 0: no cap; else the strongest, spread over the image
  int grid = 8;           // cells per side for spreading the cap
  // Which keypoints the cap keeps: the strongest, spread over the grid; or the largest (coarsest
  // scale first, strongest among equal scales), as COLMAP's SIFT does.
  std::string keep = "strongest";
  // Sub-pixel localisation: the quadratic fit is moved to the neighbouring sample while its offset
  // exceeds half a sample (up to 3 moves) and kept only within half a sample; off: one fit, kept
  // within one sample.
  bool refine_location = false;
  // Detect on the image doubled in size (bilinear), as SIFT's first octave does: keypoints at half
  // the smallest scale the filters sample, with positions to half the pixel; an octave is added,
  // so the coarsest scale stays. Keypoints and scales are given in the image's own pixels.
  // off | on | auto: doubled when the image at its own size gives fewer keypoints than
  // max_keypoints (small or weakly textured images; a large image that fills the budget is
  // not doubled, at four times the cost, for features the cap would drop).
  std::string upsample = "off";
  int threads = 0;        // 0: all cores
  void validate() const;  // throws std::invalid_argument naming the option
  // The options a config may set, each declared once (pipelines include the rows they expose).
  static const OptionTable<SurfOptions>& table();
};

struct MatchOptions {
  bool brute_force = false;  // exact nearest neighbours instead of the kd-tree (faster for a few hundred features)
  double ratio = 0.8;
  bool mutual = true;
  bool laplacian_gating = true;
  int trees = 4;
  int checks = 64;
  void validate() const;
  // The options a config may set, each declared once (pipelines include the rows they expose).
  static const OptionTable<MatchOptions>& table();
};

struct PatchRefineOptions {
  int half = 7;             // the patch: (2 half + 1)^2 samples
  double extent = 3.0;      // its half-width in the reference keypoint's sigmas
  int iterations = 20;      // Gauss-Newton steps at most
  double tolerance = 0.01;  // converged: a step that moves no sample more than this (px)
  double min_ncc = 0.85;    // normalised cross-correlation the aligned patches must reach
  double max_shift = 0.5;   // in the target keypoint's sigmas (at least 1.5 px): farther is another point
};

}  // namespace bench
