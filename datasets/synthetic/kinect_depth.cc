#include "datasets/synthetic/kinect_depth.h"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <random>

namespace bench {
namespace {

// The ray-to-normal angle of the surface at (x, y), from the depth of its neighbours (degrees;
// -1 where a neighbour is missing).
double grazingDeg(const cv::Mat& z, const Intrinsics& K, int x, int y) {
  if (x < 1 || y < 1 || x + 1 >= z.cols || y + 1 >= z.rows) return -1;
  const auto point = [&](int u, int v) {
    const double d = z.at<float>(v, u);
    return Vec3((u - K.cx) / K.fx * d, (v - K.cy) / K.fy * d, d);
  };
  for (const auto& [u, v] : {std::pair{x - 1, y}, {x + 1, y}, {x, y - 1}, {x, y + 1}})
    if (!(z.at<float>(v, u) > 0)) return -1;
  const Vec3 n = (point(x + 1, y) - point(x - 1, y)).cross(point(x, y + 1) - point(x, y - 1));
  const Vec3 ray = point(x, y);
  const double c = std::abs(n.dot(ray)) / (n.norm() * ray.norm());
  return std::acos(std::min(1.0, c)) * 180.0 / M_PI;
}

// Probability of losing a reading on a ramp from `start` (0) to `end` (1).
double ramp(double v, double start, double end) { return std::clamp((v - start) / (end - start), 0.0, 1.0); }

}  // namespace

cv::Mat kinectDepth(const cv::Mat& depth, const cv::Mat& projector_depth, const cv::Mat& intensity, const Intrinsics& K, const KinectModel& m,
                    std::uint64_t seed) {
  CV_Assert(depth.type() == CV_32F && projector_depth.type() == CV_32F && depth.size() == projector_depth.size() && intensity.size() == depth.size());
  cv::Mat gray;
  if (intensity.channels() == 3)
    cv::cvtColor(intensity, gray, cv::COLOR_BGR2GRAY);
  else
    gray = intensity;
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> U(0.0, 1.0);
  std::normal_distribution<double> N(0.0, 1.0);
  const double bf = m.baseline_m * K.fx;  // disparity times depth, pixel metres
  cv::Mat out(depth.size(), CV_32F, cv::Scalar(0));
  for (int y = 0; y < depth.rows; ++y)
    for (int x = 0; x < depth.cols; ++x) {
      const double z = depth.at<float>(y, x);
      if (!(z > 0)) continue;
      // Lit by the projector? The point, in the projector's frame, against what the projector sees there.
      const double X = (x - K.cx) / K.fx * z - m.baseline_m, Y = (y - K.cy) / K.fy * z;
      const double u = K.fx * X / z + K.cx, v = K.fy * Y / z + K.cy;
      const int ui = static_cast<int>(std::lround(u)), vi = static_cast<int>(std::lround(v));
      if (ui < 0 || vi < 0 || ui >= depth.cols || vi >= depth.rows) continue;  // outside the pattern
      const double zp = projector_depth.at<float>(vi, ui);
      if (!(zp > 0) || zp < z * (1 - 0.02) - 0.01) continue;  // something nearer the projector shadows it
      // Enough light back?
      const double g = grazingDeg(depth, K, x, y);
      if (g >= 0 && U(rng) < ramp(g, m.grazing_start_deg, m.grazing_end_deg)) continue;
      if (U(rng) < ramp(gray.at<std::uint8_t>(y, x) / 255.0, m.dark_start, m.dark_end)) continue;
      // Disparity, measured with noise and in steps.
      const double d = bf / z + N(rng) * m.disparity_sigma_px;
      const double dq = std::round(d / m.disparity_step_px) * m.disparity_step_px;
      if (!(dq > 0)) continue;
      const double zm = bf / dq;
      if (zm < m.min_range_m || zm > m.max_range_m) continue;
      out.at<float>(y, x) = static_cast<float>(zm);
    }
  // Flicker at depth edges (on the exact depth's jumps): missing, a neighbour's reading, or its own.
  cv::Mat result = out.clone();
  const int r = m.edge_px;
  std::uniform_int_distribution<int> offset(-r, r);
  for (int y = 0; y < depth.rows; ++y)
    for (int x = 0; x < depth.cols; ++x) {
      const double z = depth.at<float>(y, x);
      bool edge = false;
      for (int dy = -r; dy <= r && !edge; ++dy)
        for (int dx = -r; dx <= r && !edge; ++dx) {
          const int xx = x + dx, yy = y + dy;
          if (xx < 0 || yy < 0 || xx >= depth.cols || yy >= depth.rows) continue;
          const double n = depth.at<float>(yy, xx);
          edge = (n > 0) != (z > 0) || (z > 0 && std::abs(n - z) > m.edge_jump * z);
        }
      if (!edge) continue;
      const double p = U(rng);
      if (p < 1.0 / 3) {
        result.at<float>(y, x) = 0;
      } else if (p < 2.0 / 3) {
        const int xx = std::clamp(x + offset(rng), 0, depth.cols - 1), yy = std::clamp(y + offset(rng), 0, depth.rows - 1);
        result.at<float>(y, x) = out.at<float>(yy, xx);
      }
    }
  return result;
}

}  // namespace bench
