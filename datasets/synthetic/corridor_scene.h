#pragma once
// The synthetic scene: a building corridor with doors, as textured rectangles, and the smooth
// camera trajectory that walks down it. Geometry only; no I/O.
// World frame: x along the corridor, y to the left, z up (metres).
#include <cstdint>
#include <string>
#include <vector>

#include "src/core/geometry.h"

namespace bench {

struct Quad {
  Vec3 origin;   // one corner
  Vec3 axis_u;   // edge from the corner (full length)
  Vec3 axis_v;   // the other edge (full length)
  int material;  // index into the scene's materials
  bool door;     // part of a door (leaf or jamb): goes into the door model
  Vec3 normal() const { return axis_u.cross(axis_v).normalized(); }
};

struct Material {
  Vec3 color;       // base albedo, RGB in [0, 1]
  double contrast;  // texture amplitude
  std::uint32_t seed;
};

struct CorridorScene {
  double length = 10.0, width = 2.0, height = 2.6;
  std::vector<Quad> quads;  // normals point into the corridor (towards the viewer)
  std::vector<Material> materials;
};

// Corridor with doors on both walls, deterministic for a seed.
CorridorScene makeCorridor(std::uint32_t seed);

// Albedo of a material at surface coordinates (u, v) in metres, band-limited to features larger
// than `footprint` metres (the size of a pixel there), so that distant texture does not alias.
Vec3 shade(const Material& m, double u, double v, double footprint);

// Camera-to-world pose at parameter s in [0, 1] along the walk (OpenCV camera axes: x right,
// y down, z forward). The heading swings so that the doors leave and re-enter the view.
Pose corridorCameraPose(const CorridorScene& scene, double s);

}  // namespace bench
