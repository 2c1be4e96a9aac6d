#pragma once
// The pinhole camera: focal lengths and principal point in pixels (the centre of the first pixel
// at 0), and the image size when it is known. One type for datasets, pipelines and geometry.
#include "src/core/geometry.h"

namespace bench {

struct Intrinsics {
  double fx = 0, fy = 0, cx = 0, cy = 0;
  int width = 0, height = 0;  // 0: not known (geometry alone needs only fx fy cx cy)

  // The pixel of a point in camera coordinates (z > 0).
  Eigen::Vector2d project(const Vec3& pc) const { return {fx * pc.x() / pc.z() + cx, fy * pc.y() / pc.z() + cy}; }
  // The ray through pixel (u, v), at depth 1.
  Vec3 ray(double u, double v) const { return Vec3((u - cx) / fx, (v - cy) / fy, 1.0); }
  // The intrinsics of the image resized by factor f (pixel centres preserved).
  Intrinsics scaled(double f) const;
  bool valid() const { return fx > 0 && fy > 0 && width > 0 && height > 0; }
};

}  // namespace bench
