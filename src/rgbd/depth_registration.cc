#include "src/rgbd/depth_registration.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

namespace bench {

cv::Mat registerDepth(const cv::Mat& depth, const Intrinsics& K, const DepthRegistration& r) {
  if (depth.type() != CV_32F) throw std::invalid_argument("registerDepth: depth must be CV_32F metres");
  if (r.identity()) return depth.clone();
  const int W = depth.cols, H = depth.rows;
  std::vector<double> rx(static_cast<std::size_t>(W)), ry(static_cast<std::size_t>(H));  // the pixels' rays: (rx, ry, 1)
  for (int u = 0; u < W; ++u) rx[static_cast<std::size_t>(u)] = (u - K.cx) / K.fx;
  for (int v = 0; v < H; ++v) ry[static_cast<std::size_t>(v)] = (v - K.cy) / K.fy;
  const double tx = r.offset.x(), ty = r.offset.y(), tz = r.offset.z();
  // The depth camera's readings as inverse depth (scale and shift applied; 0: none), for the
  // interpolation below: on a plane, inverse depth is linear in the pixel coordinates.
  cv::Mat inv(depth.size(), CV_32F, cv::Scalar(0));
  // First every reading moved to the colour pixel nearest to where it lands (the nearest surface
  // kept): right to within the depth change across half a pixel, millimetres on a slanted wall.
  cv::Mat out(depth.size(), CV_32F, cv::Scalar(0));
  for (int v = 0; v < H; ++v) {
    const float* row = depth.ptr<float>(v);
    float* inv_row = inv.ptr<float>(v);
    for (int u = 0; u < W; ++u) {
      if (!(row[u] > 0)) continue;
      const double z = r.scale * row[u] + r.shift;
      if (!(z > 0)) continue;
      inv_row[u] = static_cast<float>(1 / z);
      const double Z = z + tz;  // the point in the colour camera's frame
      if (!(Z > 0)) continue;
      const double iZ = 1 / Z;
      const double uc = K.fx * (rx[static_cast<std::size_t>(u)] * z + tx) * iZ + K.cx,
                   vc = K.fy * (ry[static_cast<std::size_t>(v)] * z + ty) * iZ + K.cy;
      if (!(uc > -0.5 && vc > -0.5 && uc < W - 0.5 && vc < H - 0.5)) continue;
      float& d = out.at<float>(static_cast<int>(vc + 0.5), static_cast<int>(uc + 0.5));
      if (d == 0 || Z < d) d = static_cast<float>(Z);  // the nearest surface hides what is behind it
    }
  }
  // Then each colour pixel's own depth: the point on its ray at that depth, seen from the depth
  // camera, takes the depth camera's reading there, interpolated (the offset is small: one step
  // of this fixed point is within the readings' own rounding). Where the four readings around it
  // are not of one surface (5 %), or it lands on another, the first value stays.
  for (int v = 0; v < H; ++v) {
    float* row = out.ptr<float>(v);
    for (int u = 0; u < W; ++u) {
      if (!(row[u] > 0)) continue;
      const double z = row[u], zd = z - tz;  // along this ray, in the depth camera's frame
      if (!(zd > 0)) continue;
      const double izd = 1 / zd;
      const double x = K.fx * (rx[static_cast<std::size_t>(u)] * z - tx) * izd + K.cx,
                   y = K.fy * (ry[static_cast<std::size_t>(v)] * z - ty) * izd + K.cy;
      if (!(x >= 0 && y >= 0 && x < W - 1 && y < H - 1)) continue;
      const int x0 = static_cast<int>(x), y0 = static_cast<int>(y);
      const float* i0 = inv.ptr<float>(y0) + x0;
      const float* i1 = inv.ptr<float>(y0 + 1) + x0;
      const float a = i0[0], b = i0[1], c = i1[0], d = i1[1];
      const float lo = std::min(std::min(a, b), std::min(c, d)), hi = std::max(std::max(a, b), std::max(c, d));
      if (!(lo > 0) || hi - lo > 0.05f * lo) continue;
      const double fx = x - x0, fy = y - y0;
      const double z_new = 1 / ((1 - fy) * ((1 - fx) * a + fx * b) + fy * ((1 - fx) * c + fx * d)) + tz;
      if (std::abs(z_new - z) <= 0.05 * z) row[u] = static_cast<float>(z_new);
    }
  }
  return out;
}

}  // namespace bench
