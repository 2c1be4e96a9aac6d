#pragma once
// The synthetic corridor: a building corridor with doors, as textured rectangles, and the smooth
// camera trajectory that walks down it. Geometry only; no I/O.
// World frame: x along the corridor, y to the left, z up (metres).
#include <cstdint>

#include "datasets/synthetic/quad_scene.h"

namespace bench {

struct CorridorScene : QuadScene {
  double length = 10.0, width = 2.0, height = 2.6;
};

// Corridor with doors on both walls, deterministic for a seed.
CorridorScene makeCorridor(std::uint32_t seed);

// Camera-to-world pose at parameter s in [0, 1] along the walk (OpenCV camera axes: x right,
// y down, z forward). The heading swings so that the doors leave and re-enter the view.
Pose corridorCameraPose(const CorridorScene& scene, double s);

}  // namespace bench
