#pragma once
// Keypoint refinement by patch alignment: a keypoint's position in one image moved to where the
// image around it looks as the image around a reference keypoint (its match) does — Lucas-Kanade
// with an affine warp and a gain and bias, on the level of an image pyramid that suits the
// keypoints' scale. Detectors place a blob's centre only to a fraction of its scale (SURF's
// error grows with it); two views of one point aligned by their pixels agree to far less. Used
// on a track, every observation aligned to one reference, so that all of them see one point.
// Numerics only.
#include <opencv2/core.hpp>
#include <vector>

#include "src/features/feature_options.h"

namespace bench {

// Gaussian pyramid of a grey image as float (level 0: the image), with each level's gradients.
struct ImagePyramid {
  std::vector<cv::Mat> levels, gx, gy;  // CV_32F; gx, gy: d/dx, d/dy in the level's own pixels
};
ImagePyramid buildImagePyramid(const cv::Mat& gray, int levels);

struct PatchKeypoint {
  double x = 0, y = 0;  // pixels of level 0
  double scale = 1;     // sigma, px
  double angle = 0;     // radians, atan2(dy, dx) in image coordinates (y down)
};

struct PatchRefineResult {
  enum class Why { Ok, Outside, Flat, Diverged, NotConverged, Uncorrelated, TooFar, Warped };
  static constexpr int kWhys = static_cast<int>(Why::Warped) + 1;  // Warped stays the last
  // "ok", "outside", "flat", "diverged", "not_converged", "uncorrelated", "too_far", "warped"
  static const char* name(Why w);
  bool ok = false;
  Why why = Why::Ok;    // what it failed on
  double x = 0, y = 0;  // the target's refined position (level-0 pixels)
  double ncc = 0;
};

// The reference's side, sampled once for every keypoint aligned to it: the patch, weighted and
// normalised, and the sampling that made it. Empty (`ok` false) at the image border or on a flat patch.
struct ReferencePatch {
  bool ok = false;
  PatchRefineResult::Why why = PatchRefineResult::Why::Ok;  // Outside or Flat when not ok
  double spacing = 1;                                       // between samples, level-0 px of the reference
  double scale = 1, angle = 0;
  std::vector<float> T;  // (2 half + 1)^2 samples, zero mean and unit deviation under the window
};
ReferencePatch sampleReference(const ImagePyramid& ref, const PatchKeypoint& reference, const PatchRefineOptions& o);

// Where `target` (a keypoint of `tgt`) sees what the reference patch shows: the warp starts from
// the keypoints' scale ratio and orientation difference and is refined; not ok when it leaves
// the image, does not converge, moves too far or the patches do not correlate.
PatchRefineResult refineToPatch(const ReferencePatch& reference, const ImagePyramid& tgt, const PatchKeypoint& target, const PatchRefineOptions& o);

// Both steps for one pair.
PatchRefineResult refineToReference(const ImagePyramid& ref, const PatchKeypoint& reference, const ImagePyramid& tgt, const PatchKeypoint& target,
                                    const PatchRefineOptions& o);

}  // namespace bench
