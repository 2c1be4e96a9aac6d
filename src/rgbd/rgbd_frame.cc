#include "src/rgbd/rgbd_frame.h"

#include <cmath>
#include <limits>
#include <stdexcept>

namespace bench {

double depthAt(const cv::Mat& d, double x, double y, const DepthLiftOptions& o) {
  if (d.empty()) return 0;
  auto valid = [&](int r, int c) {
    if (r < 0 || c < 0 || r >= d.rows || c >= d.cols) return 0.0;
    const double z = d.at<float>(r, c);
    return (z >= o.min_depth && z <= o.max_depth) ? z : 0.0;
  };
  if (o.bilinear) {
    const int x0 = static_cast<int>(std::floor(x)), y0 = static_cast<int>(std::floor(y));
    const double a = x - x0, b = y - y0;
    const double z00 = valid(y0, x0), z01 = valid(y0, x0 + 1), z10 = valid(y0 + 1, x0), z11 = valid(y0 + 1, x0 + 1);
    if (z00 > 0 && z01 > 0 && z10 > 0 && z11 > 0) {
      const double mn = std::min(std::min(z00, z01), std::min(z10, z11)), mx = std::max(std::max(z00, z01), std::max(z10, z11));
      if (mx - mn < 0.05 * mn)  // no depth edge between the four readings
        return (1 - b) * ((1 - a) * z00 + a * z01) + b * ((1 - a) * z10 + a * z11);
    }
  }
  const int xr = static_cast<int>(std::lround(x)), yr = static_cast<int>(std::lround(y));
  double best = 0, best_d2 = 1e9;
  for (int dy = -1; dy <= 1; ++dy)
    for (int dx = -1; dx <= 1; ++dx) {
      const double z = valid(yr + dy, xr + dx);
      if (z <= 0) continue;
      const double d2 = (xr + dx - x) * (xr + dx - x) + (yr + dy - y) * (yr + dy - y);
      if (d2 < best_d2) {
        best_d2 = d2;
        best = z;
      }
    }
  return best;
}

RgbdFrame makeRgbdFrame(const cv::Mat& gray, const cv::Mat& depth_m, const Intrinsics& K, const SurfOptions& so, const DepthLiftOptions& lo) {
  RgbdFrame f;
  f.features = detectSurf(gray, so);
  f.points.reserve(f.features.keypoints.size());
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (const SurfKeypoint& k : f.features.keypoints) {
    const double z = depthAt(depth_m, k.x, k.y, lo);
    if (z > 0) {
      f.points.push_back(backProject(K, k.x, k.y, z));
      ++f.valid;
    } else {
      f.points.emplace_back(nan, nan, nan);
    }
  }
  return f;
}

}  // namespace bench
