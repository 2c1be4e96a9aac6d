#pragma once
// Pose graph over frames: SE(3) relative-pose edges weighted by their inliers, optimised with
// Ceres under a robust loss. Nodes are camera-to-world poses. Numerics only.
#include <vector>

#include "src/core/geometry.h"
#include "src/rgbd/rgbd_options.h"

namespace bench {

struct PoseEdge {
  int from, to;
  Pose T_from_to;  // pose of `to` in the frame of `from`: T_w_from^-1 T_w_to
  double weight;   // information scale (e.g. inlier count)
};

// Optimises `poses` in place; nodes in `fixed` (or node 0 when empty) stay. Returns the final cost.
double optimisePoseGraph(std::vector<Pose>& poses, const std::vector<PoseEdge>& edges, const std::vector<int>& fixed, const PoseGraphOptions& o);

}  // namespace bench
