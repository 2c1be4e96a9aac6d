#pragma once
// SURF, written from the published algorithm: Bay, Ess, Tuytelaars, Van Gool, "Speeded-Up Robust
// Features (SURF)", CVIU 110(3), 2008. Integral image; fast-Hessian detector (box-filter
// approximations of the second derivatives over octaves and intervals, 3x3x3 non-maximum
// suppression, quadratic sub-pixel / sub-scale interpolation); dominant orientation from Haar
// responses in a sliding pi/3 sector; 64-dimensional descriptor (128 extended, upright variants).
// Numerics only: takes an 8-bit grey image, returns keypoints and descriptors.
#include <opencv2/core.hpp>
#include <string>
#include <vector>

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

struct SurfKeypoint {
  float x = 0, y = 0;  // pixels, centre of the first pixel at (0, 0)
  float scale = 0;     // sigma = 1.2 * filter size / 9
  float angle = 0;     // radians, direction of the dominant orientation
  float response = 0;  // det(H)
  int laplacian = 0;   // sign of the trace of H: +1 or -1 (dark blob on bright, or the reverse)
};

struct SurfFeatures {
  std::vector<SurfKeypoint> keypoints;
  cv::Mat descriptors;  // CV_32F, one row per keypoint, 64 or 128 columns, unit length
  std::vector<cv::KeyPoint> toCv() const;
};

// Integral image of an 8-bit grey image: (h+1) x (w+1), CV_32S, exact sums.
cv::Mat integralImage(const cv::Mat& gray);

// Detects and describes. `gray` must be CV_8UC1.
SurfFeatures detectSurf(const cv::Mat& gray, const SurfOptions& o);

}  // namespace bench
