#include "src/core/camera.h"

#include <cmath>

namespace bench {

Intrinsics Intrinsics::scaled(double f) const {
  if (f == 1.0) return *this;
  Intrinsics k;
  k.fx = fx * f;
  k.fy = fy * f;
  k.cx = (cx + 0.5) * f - 0.5;
  k.cy = (cy + 0.5) * f - 0.5;
  k.width = static_cast<int>(std::lround(width * f));
  k.height = static_cast<int>(std::lround(height * f));
  return k;
}

}  // namespace bench
