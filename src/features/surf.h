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

#include "src/features/feature_options.h"

namespace bench {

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
