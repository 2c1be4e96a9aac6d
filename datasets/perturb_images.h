#pragma once
// A perturbation (perturbation.h) applied to one loaded image or depth map, deterministically
// from its seed and the frame's number.
#include <opencv2/core.hpp>

#include "datasets/perturbation.h"

namespace bench {

// Blur, brightness, then noise, on an 8-bit grey or colour image (in place). The noise of frame
// `frame` is the same field whether the image is loaded in colour or grey.
void perturbImage(cv::Mat& image, const Perturbation& p, std::size_t frame);
// Depth in metres (CV_32F, 0 = no reading): z + N(0, (depth_noise z^2)^2); readings pushed to or
// below 0 become no reading.
void perturbDepth(cv::Mat& depth, const Perturbation& p, std::size_t frame);

}  // namespace bench
