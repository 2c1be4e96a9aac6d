#pragma once
// The constant clock offset between an estimate and its ground truth (docs/metrics.md, "Time
// offset"): the shift of the estimate's stamps that minimises the aligned position error, with the
// ground truth's positions interpolated at the shifted stamps. Numerics only.
#include <utility>
#include <vector>

#include "src/core/trajectory.h"

namespace bench {

struct OffsetSearchOptions {
  double range = 0.5;      // seconds either side of 0
  bool with_scale = true;  // the alignment of each candidate: sim3, or se3
  bool align = true;       // false: no alignment (errors in the ground truth's frame as they are)
};

struct OffsetSearch {
  double offset = 0;                             // seconds to add to the estimate's stamps
  double rmse = 0;                               // the aligned position rmse there (interpolated ground truth)
  std::size_t used = 0;                          // estimate poses (all of them) inside the ground truth's time span at that offset
  std::vector<std::pair<double, double>> curve;  // (offset, rmse) of the coarse search
};

// On at most 5000 of the estimate's poses, evenly spread. Coarse search on a grid of half the
// estimate's median frame period (at most 4001 points) over
// [-range, range], then golden-section refinement between the best point's neighbours. A
// candidate must keep at least half of the estimate's poses inside the ground truth's span (and
// 3), so that shifting everything out of the overlap never "wins". Throws std::invalid_argument
// when no candidate does, or when a trajectory has no stamps.
OffsetSearch estimateTimeOffset(const Trajectory& gt, const Trajectory& est, const OffsetSearchOptions& o);

}  // namespace bench
