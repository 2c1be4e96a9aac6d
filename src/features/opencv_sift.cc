#include "src/features/opencv_sift.h"

#include <algorithm>
#include <opencv2/features2d.hpp>

namespace bench {

std::vector<cv::KeyPoint> detectOpenCvSift(const cv::Mat& gray, int max_keypoints, bool keep_largest, cv::Mat& descriptors) {
  std::vector<cv::KeyPoint> kp;
  if (!keep_largest || max_keypoints <= 0) {
    cv::SIFT::create(std::max(0, max_keypoints))->detectAndCompute(gray, cv::noArray(), kp, descriptors);
    return kp;
  }
  const cv::Ptr<cv::SIFT> sift = cv::SIFT::create();
  sift->detect(gray, kp);
  if (static_cast<int>(kp.size()) > max_keypoints) {
    std::sort(kp.begin(), kp.end(),
              [](const cv::KeyPoint& a, const cv::KeyPoint& b) { return a.size != b.size ? a.size > b.size : a.response > b.response; });
    kp.resize(static_cast<std::size_t>(max_keypoints));
  }
  sift->compute(gray, kp, descriptors);
  return kp;
}

}  // namespace bench
