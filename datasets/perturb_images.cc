#include "datasets/perturb_images.h"

#include <opencv2/imgproc.hpp>
#include <stdexcept>
#include <vector>

namespace bench {

void perturbImage(cv::Mat& image, const Perturbation& p, std::size_t frame) {
  if (!p.changesImages() || image.empty()) return;
  if (image.depth() != CV_8U) throw std::invalid_argument("perturbImage: an 8-bit image is expected");
  cv::Mat f;
  image.convertTo(f, CV_32F, p.brightness);
  if (p.blur > 0) cv::GaussianBlur(f, f, cv::Size(0, 0), p.blur, p.blur, cv::BORDER_REFLECT_101);
  if (p.image_noise > 0) {
    cv::Mat n(image.rows, image.cols, CV_32F);
    cv::RNG rng(perturbationSeed(p, frame, 1));
    rng.fill(n, cv::RNG::NORMAL, 0.0, p.image_noise);
    if (f.channels() > 1) {
      std::vector<cv::Mat> same(static_cast<std::size_t>(f.channels()), n);
      cv::merge(same, n);
    }
    f += n;
  }
  f.convertTo(image, image.type());  // rounded and clipped to 0..255
}

void perturbDepth(cv::Mat& depth, const Perturbation& p, std::size_t frame) {
  if (!p.changesDepth() || depth.empty()) return;
  if (depth.type() != CV_32F) throw std::invalid_argument("perturbDepth: depth in metres (32-bit float) is expected");
  cv::Mat n(depth.rows, depth.cols, CV_32F);
  cv::RNG rng(perturbationSeed(p, frame, 2));
  rng.fill(n, cv::RNG::NORMAL, 0.0, 1.0);
  for (int y = 0; y < depth.rows; ++y) {
    float* z = depth.ptr<float>(y);
    const float* e = n.ptr<float>(y);
    for (int x = 0; x < depth.cols; ++x) {
      if (!(z[x] > 0)) continue;
      const float v = z[x] + e[x] * static_cast<float>(p.depth_noise) * z[x] * z[x];
      z[x] = v > 0 ? v : 0.0f;
    }
  }
}

}  // namespace bench
