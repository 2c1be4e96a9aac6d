#pragma once
// Association of two trajectories by timestamp.
#include <cstddef>
#include <vector>

#include "src/core/trajectory.h"

namespace bench {

enum class AssociationMode {
  Evo,    // for each pose of the shorter trajectory, the nearest stamp of the other within max_diff
  Tum,    // TUM's evaluate_ate: greedy one-to-one by increasing difference, strictly below max_diff
  Index,  // by position in the files (trajectories without stamps, e.g. KITTI)
};

struct Association {
  std::vector<std::size_t> ref;  // indices into the reference (ground truth)
  std::vector<std::size_t> est;  // indices into the estimate
  std::size_t size() const { return ref.size(); }
};

// Both trajectories must have sorted stamps (see checkTrajectory) unless mode is Index.
Association associate(const Trajectory& ref, const Trajectory& est, AssociationMode mode, double max_diff);

}  // namespace bench
