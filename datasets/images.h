#pragma once
// A dataset's frames as pixels: the colour image, grey image and depth of frame i, as the
// dataset says (made upright, resized, undistorted, perturbed). OpenCV's codecs are here, not in
// the dataset's description (datasets/dataset.h).
#include <opencv2/core.hpp>

#include "datasets/dataset.h"

namespace bench {

// Colour image (BGR 8-bit, grey images converted), resized. Throws bench::Error naming the file
// when the image is missing or unreadable.
cv::Mat loadImage(const Dataset& d, std::size_t i);
// Grey 8-bit image, resized.
cv::Mat loadGray(const Dataset& d, std::size_t i);
// Depth in metres (CV_32F, 0 = no reading), resized with nearest neighbour.
cv::Mat loadDepth(const Dataset& d, std::size_t i);

}  // namespace bench
