#pragma once
// OpenCV's SIFT (in its main module since 4.4) with a choice of what its cap keeps: OpenCV's own
// cap (the strongest responses) or the largest keypoints (the coarsest scales first, the strongest
// among equal scales: COLMAP's choice). Numerics only.
#include <opencv2/core.hpp>
#include <vector>

namespace bench {

// Keypoints of an 8-bit grey image and their descriptors (one row each); `max_keypoints` 0: all.
std::vector<cv::KeyPoint> detectOpenCvSift(const cv::Mat& gray, int max_keypoints, bool keep_largest, cv::Mat& descriptors);

}  // namespace bench
