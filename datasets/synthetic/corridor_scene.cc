#include "datasets/synthetic/corridor_scene.h"

#include <cmath>
#include <random>

namespace bench {
namespace {

Quad quad(const Vec3& o, const Vec3& u, const Vec3& v, int mat, bool door = false) { return {o, u, v, mat, door}; }

}  // namespace

CorridorScene makeCorridor(std::uint32_t seed) {
  CorridorScene s;
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> U(0.0, 1.0);
  auto material = [&](const Vec3& c, double contrast) { return addMaterial(s, rng, c, contrast); };
  const int floor_m = material({0.45, 0.40, 0.35}, 0.9);
  const int ceil_m = material({0.85, 0.85, 0.82}, 0.6);
  const int wall_l = material({0.75, 0.70, 0.60}, 0.9);
  const int wall_r = material({0.60, 0.70, 0.75}, 0.9);
  const int end_m = material({0.70, 0.60, 0.70}, 0.9);
  const int door_m = material({0.40, 0.22, 0.10}, 0.7);
  const int jamb_m = material({0.95, 0.95, 0.95}, 0.25);

  const double L = s.length, W = s.width, H = s.height, hw = W / 2;
  // Floor and ceiling, normals up and down, into the corridor.
  // The floor reaches into the door recesses (depth 0.12 m below) so no gap shows there.
  s.quads.push_back(quad({0, -hw - 0.12, 0}, {L, 0, 0}, {0, W + 0.24, 0}, floor_m));  // normal +z
  s.quads.push_back(quad({0, hw, H}, {L, 0, 0}, {0, -W, 0}, ceil_m));                 // normal -z
  // End walls.
  s.quads.push_back(quad({0, -hw, 0}, {0, W, 0}, {0, 0, H}, end_m));  // x = 0, normal +x
  s.quads.push_back(quad({L, hw, 0}, {0, -W, 0}, {0, 0, H}, end_m));  // x = L, normal -x

  // Doors: openings in the side walls, the leaf recessed by `depth`, with three jambs.
  const double door_w = 0.9, door_h = 2.05, depth = 0.12;
  struct Door {
    double x0;
    bool left;
  };
  std::vector<Door> doors;
  for (double x = 1.6; x + 1.1 + door_w + 0.2 < L - 0.5; x += 2.3) {
    const double jitter = (U(rng) - 0.5) * 0.4;
    doors.push_back({x + jitter, true});
    doors.push_back({x + 1.1 + jitter * 0.5, false});
  }
  for (int side = 0; side < 2; ++side) {
    const bool left = side == 0;
    const double y = left ? hw : -hw;
    const int wm = left ? wall_l : wall_r;
    // Left wall (y = +hw) has normal -y; right wall (y = -hw) normal +y.
    auto wallRect = [&](double x0, double x1, double z0, double z1) {
      if (x1 - x0 <= 1e-9 || z1 - z0 <= 1e-9) return;
      if (left)
        s.quads.push_back(quad({x0, y, z0}, {x1 - x0, 0, 0}, {0, 0, z1 - z0}, wm));
      else
        s.quads.push_back(quad({x0, y, z0}, {0, 0, z1 - z0}, {x1 - x0, 0, 0}, wm));
    };
    double x = 0;
    for (const Door& d : doors) {
      if (d.left != left) continue;
      wallRect(x, d.x0, 0, H);
      wallRect(d.x0, d.x0 + door_w, door_h, H);
      x = d.x0 + door_w;
      const double yl = left ? hw + depth : -hw - depth;  // the recessed leaf plane
      const double sgn = left ? 1.0 : -1.0;
      // Leaf, facing into the corridor.
      if (left)
        s.quads.push_back(quad({d.x0, yl, 0}, {door_w, 0, 0}, {0, 0, door_h}, door_m, true));
      else
        s.quads.push_back(quad({d.x0, yl, 0}, {0, 0, door_h}, {door_w, 0, 0}, door_m, true));
      // Jambs: at x = x0 (normal +x), at x = x0 + w (normal -x), and the head (normal -z).
      const Vec3 into(0, sgn * depth, 0);
      s.quads.push_back(quad({d.x0, y, 0}, left ? into : Vec3(0, 0, door_h), left ? Vec3(0, 0, door_h) : into, jamb_m, true));
      s.quads.push_back(quad({d.x0 + door_w, y, 0}, left ? Vec3(0, 0, door_h) : into, left ? into : Vec3(0, 0, door_h), jamb_m, true));
      s.quads.push_back(quad({d.x0, y, door_h}, left ? into : Vec3(door_w, 0, 0), left ? Vec3(door_w, 0, 0) : into, jamb_m, true));
    }
    wallRect(x, L, 0, H);
  }
  return s;
}

Pose corridorCameraPose(const CorridorScene& scene, double s) {
  const double x = 1.0 + s * (scene.length * 0.55);
  const double y = 0.2 * std::sin(2 * M_PI * 0.8 * s);
  const double z = 1.45 + 0.05 * std::sin(2 * M_PI * 2.0 * s);
  // About +-26 degrees: the side walls and their doors swing in and out of view, while the view
  // always keeps some depth down the corridor (a wall filling the view is degenerate for SfM).
  const double yaw = 0.45 * std::sin(2 * M_PI * 1.0 * s);
  const double pitch = 0.08 * std::sin(2 * M_PI * 1.7 * s + 0.5);
  const double roll = 0.03 * std::sin(2 * M_PI * 1.1 * s);
  return headingPose(yaw, pitch, roll, Vec3(x, y, z));
}

}  // namespace bench
