#include "datasets/synthetic/quad_scene.h"

#include <algorithm>
#include <Eigen/Geometry>
#include <cmath>

namespace bench {
namespace {

std::uint32_t hash3(std::int64_t x, std::int64_t y, std::uint32_t seed) {
  std::uint64_t h =
      static_cast<std::uint64_t>(x) * 0x9E3779B97F4A7C15ull ^ (static_cast<std::uint64_t>(y) + 0x632BE59BD9B4E019ull) * 0xBF58476D1CE4E5B9ull;
  h ^= seed * 0x94D049BB133111EBull;
  h ^= h >> 31;
  h *= 0xD6E8FEB86659FD93ull;
  h ^= h >> 32;
  return static_cast<std::uint32_t>(h);
}

double lattice(std::int64_t x, std::int64_t y, std::uint32_t seed) { return (hash3(x, y, seed) & 0xFFFFFF) / double(0xFFFFFF); }

// Smooth value noise in [0, 1].
double valueNoise(double x, double y, std::uint32_t seed) {
  const double fx = std::floor(x), fy = std::floor(y);
  const auto ix = static_cast<std::int64_t>(fx), iy = static_cast<std::int64_t>(fy);
  double tx = x - fx, ty = y - fy;
  tx = tx * tx * (3 - 2 * tx);
  ty = ty * ty * (3 - 2 * ty);
  const double a = lattice(ix, iy, seed), b = lattice(ix + 1, iy, seed);
  const double c = lattice(ix, iy + 1, seed), d = lattice(ix + 1, iy + 1, seed);
  return (a * (1 - tx) + b * tx) * (1 - ty) + (c * (1 - tx) + d * tx) * ty;
}

}  // namespace

int addMaterial(QuadScene& scene, std::mt19937& rng, const Vec3& color, double contrast) {
  scene.materials.push_back({color, contrast, static_cast<std::uint32_t>(rng())});
  return static_cast<int>(scene.materials.size() - 1);
}

Pose headingPose(double yaw, double pitch, double roll, const Vec3& centre) {
  // Camera axes at zero angles: z forward = +x, x right = -y, y down = -z.
  Mat3 R0;
  R0.col(0) = Vec3(0, -1, 0);
  R0.col(1) = Vec3(0, 0, -1);
  R0.col(2) = Vec3(1, 0, 0);
  const Mat3 Rz = Eigen::AngleAxisd(yaw, Vec3::UnitZ()).toRotationMatrix();
  const Mat3 Ry = Eigen::AngleAxisd(-pitch, Vec3::UnitY()).toRotationMatrix();
  const Mat3 Rx = Eigen::AngleAxisd(roll, Vec3::UnitX()).toRotationMatrix();
  return makePose(Rz * Ry * Rx * R0, centre);
}

Vec3 shade(const Material& m, double u, double v, double footprint) {
  // Fades a feature of size lambda out as it nears the pixel footprint (no aliasing far away).
  auto weight = [&](double lambda) {
    const double ratio = lambda / (2.5 * footprint);
    return ratio >= 1.0 ? 1.0 : (ratio <= 0.5 ? 0.0 : (ratio - 0.5) * 2.0);
  };
  // Octaves of value noise from 0.6 m down to 5 mm, with slowly falling amplitude: texture at
  // every scale the camera sees, so that blob and corner detectors find features near and far.
  double sum = 0, norm = 0, amp = 1.0, lambda = 0.6;
  for (int k = 0; k < 7; ++k, amp *= 0.85, lambda *= 0.45) {
    const double w = weight(lambda);
    const double n = valueNoise(u / lambda + 17.3 * k, v / lambda - 5.1 * k, m.seed + static_cast<std::uint32_t>(k));
    sum += amp * (w * n + (1 - w) * 0.5);
    norm += amp;
  }
  double t = 0.5 + (sum / norm - 0.5) * 2.6;
  // Sharp-edged blobs at three scales: light or dark spots with crisp outlines.
  const double blob_sizes[3] = {0.30, 0.11, 0.045};
  for (int k = 0; k < 3; ++k) {
    const double w = weight(blob_sizes[k]);
    if (w <= 0) continue;
    const double b = valueNoise(u / blob_sizes[k] + 3.7 * k, v / blob_sizes[k] + 9.1 * k, m.seed ^ (0xA5A5u + 977u * k));
    if (b > 0.72) t = t + w * ((k % 2 ? 0.15 : 0.9) - t) * 0.85;
  }
  const double g = std::max(0.0, std::min(1.0, 0.5 + (t - 0.5) * m.contrast));
  const double h = valueNoise(u / 0.7, v / 0.7, m.seed ^ 0x5A5Au);  // slow hue drift
  Vec3 c = m.color * (0.3 + 1.0 * g);
  c[0] *= 0.9 + 0.2 * h;
  c[2] *= 1.1 - 0.2 * h;
  return c.cwiseMax(0.0).cwiseMin(1.0);
}

}  // namespace bench
