#include "datasets/dataset.h"

namespace bench {

Trajectory Dataset::groundTruth() const {
  if (!ground_truth.empty()) return ground_truth;
  Trajectory t;
  for (const Frame& f : frames)
    if (f.gt) t.push(f.stamp, *f.gt);
  return t;
}

std::size_t Dataset::framesWithGroundTruth() const {
  if (!ground_truth.empty()) return frames.size();
  std::size_t n = 0;
  for (const Frame& f : frames) n += f.gt.has_value();
  return n;
}

const Intrinsics& Dataset::intrinsics(std::size_t i) const {
  const Frame& f = frames.at(i);
  return f.K ? *f.K : K;
}

bool Dataset::perFrameIntrinsics() const {
  for (const Frame& f : frames)
    if (f.K) return true;
  return false;
}

}  // namespace bench
