#pragma once
// The synthetic courtyard (#18's loop-heavy scene): four facades with recessed windows around a
// paved yard, and a camera that walks one loop inside it looking out at the walls, so that its
// last views see the wall its first views saw (the loop an incremental SfM must close). Wide
// baselines (20-40 views for the whole loop), high resolution. Geometry only; no I/O.
// World frame: the yard centred on the origin, x east, y north, z up (metres).
#include <cstdint>

#include "datasets/synthetic/quad_scene.h"

namespace bench {

struct CourtyardScene : QuadScene {
  double half_x = 15.0, half_y = 12.0, height = 8.0;  // the yard: [-half_x, half_x] x [-half_y, half_y]
  double loop_x = 3.5, loop_y = 2.8;                  // semi-axes of the camera's loop
};

// Deterministic for a seed (materials, window layout, the planters standing along the walls).
CourtyardScene makeCourtyard(std::uint32_t seed);

// Camera-to-world pose at s in [0, 1): the share of the loop walked (s = 1 would be s = 0 again).
// OpenCV camera axes (x right, y down, z forward); the camera looks outwards, a little up.
Pose courtyardCameraPose(const CourtyardScene& scene, double s);

}  // namespace bench
