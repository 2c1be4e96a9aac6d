#pragma once
// What the synthetic scenes are made of: textured rectangles (quads) and their materials, and the
// band-limited procedural texture the renderer paints them with. Geometry only; no I/O.
#include <cstdint>
#include <random>
#include <vector>

#include "src/core/geometry.h"

namespace bench {

struct Quad {
  Vec3 origin;   // one corner
  Vec3 axis_u;   // edge from the corner (full length; at right angles to axis_v unless a triangle)
  Vec3 axis_v;   // the other edge (full length)
  int material;  // index into the scene's materials
  bool door;     // part of a door (leaf or jamb): goes into the door model
  // The triangle (origin, origin + axis_u, origin + axis_v) instead of the rectangle: the caps of
  // polygonal prisms (the ring's object); its edges may meet at any angle.
  bool triangle = false;
  // Added to the texture's coordinates (metres): faces of one material at one distance from the
  // origin, turned a quarter apart, are otherwise given the same window of the texture (its
  // coordinates are world axes chosen by the normal), copies no real object has.
  double texture_u = 0, texture_v = 0;
  Vec3 normal() const { return axis_u.cross(axis_v).normalized(); }
};

struct Material {
  Vec3 color;       // base albedo, RGB in [0, 1]
  double contrast;  // texture amplitude
  std::uint32_t seed;
};

struct QuadScene {
  std::vector<Quad> quads;  // normals towards where the cameras are
  std::vector<Material> materials;
  // Every quad is the visible side of a solid, seen only from the side its normal points to: the
  // renderer may skip the quads a camera sees from behind.
  bool one_sided = false;
};

// Adds a material with the next seed from rng; returns its index.
int addMaterial(QuadScene& scene, std::mt19937& rng, const Vec3& color, double contrast);

// Camera-to-world pose of a camera at `centre` with heading `yaw` about +z (0: looking along +x),
// `pitch` up and `roll` about its optical axis; OpenCV camera axes (x right, y down, z forward).
Pose headingPose(double yaw, double pitch, double roll, const Vec3& centre);

// Albedo of a material at surface coordinates (u, v) in metres, band-limited to features larger
// than `footprint` metres (the size of a pixel there), so that distant texture does not alias.
Vec3 shade(const Material& m, double u, double v, double footprint);

}  // namespace bench
