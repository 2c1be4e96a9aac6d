#include "datasets/synthetic/room_scene.h"

#include <cmath>
#include <random>

namespace bench {
namespace {

// The five faces of a box that can be seen (not its bottom), normals out.
void addBox(QuadScene& s, const Vec3& lo, const Vec3& hi, int material) {
  const Vec3 d = hi - lo;
  const Vec3 X(d.x(), 0, 0), Y(0, d.y(), 0), Z(0, 0, d.z());
  s.quads.push_back({lo + Z, X, Y, material, false});  // top, +z
  s.quads.push_back({lo, X, Z, material, false});      // y = lo, -y
  s.quads.push_back({lo + Y, Z, X, material, false});  // y = hi, +y
  s.quads.push_back({lo, Z, Y, material, false});      // x = lo, -x
  s.quads.push_back({lo + X, Y, Z, material, false});  // x = hi, +x
}

}  // namespace

RoomScene makeRoom(std::uint32_t seed) {
  RoomScene s;
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> U(0.0, 1.0);
  auto material = [&](const Vec3& c, double contrast) { return addMaterial(s, rng, c, contrast); };
  const double L = s.length, W = s.width, H = s.height;
  const int floor_m = material({0.55, 0.42, 0.30}, 0.9);
  const int ceil_m = material({0.88, 0.88, 0.86}, 0.4);
  const int wall_m[4] = {material({0.80, 0.76, 0.66}, 0.8), material({0.66, 0.74, 0.78}, 0.8), material({0.78, 0.70, 0.72}, 0.8),
                         material({0.72, 0.78, 0.66}, 0.8)};
  const int wood_m = material({0.60, 0.45, 0.28}, 0.9);
  const int cabinet_m = material({0.85, 0.85, 0.80}, 0.6);
  const int dark_m = material({0.05, 0.05, 0.06}, 0.3);  // the sofa and the screen: too dark for the IR pattern
  const int pillar_m = material({0.70, 0.68, 0.64}, 0.9);
  // Floor and ceiling, normals into the room.
  s.quads.push_back({Vec3(0, 0, 0), Vec3(L, 0, 0), Vec3(0, W, 0), floor_m, false});
  s.quads.push_back({Vec3(0, W, H), Vec3(L, 0, 0), Vec3(0, -W, 0), ceil_m, false});
  // Walls, normals in (u x v): y = 0 (+y), x = L (-x), y = W (-y), x = 0 (+x).
  const Vec3 up(0, 0, H);
  s.quads.push_back({Vec3(0, 0, 0), up, Vec3(L, 0, 0), wall_m[0], false});
  s.quads.push_back({Vec3(L, 0, 0), up, Vec3(0, W, 0), wall_m[1], false});
  s.quads.push_back({Vec3(L, W, 0), up, Vec3(-L, 0, 0), wall_m[2], false});
  s.quads.push_back({Vec3(0, W, 0), up, Vec3(0, -W, 0), wall_m[3], false});
  // Posters, 1 cm off each wall, each its own material (strong texture, like prints).
  for (int wall = 0; wall < 4; ++wall) {
    const double span = wall % 2 == 0 ? L : W;
    for (int k = 0; k < 2; ++k) {
      const double w = 0.6 + 0.4 * U(rng), h = 0.5 + 0.4 * U(rng);
      const double a = (k + 0.5) * span / 2 - w / 2 + (U(rng) - 0.5) * 0.4, b = 1.1 + 0.4 * U(rng);
      const int m = material({0.3 + 0.6 * U(rng), 0.3 + 0.6 * U(rng), 0.3 + 0.6 * U(rng)}, 1.0);
      const double e = 0.01;
      const Vec3 v(0, 0, h);  // u x v into the room, as the wall's
      if (wall == 0) s.quads.push_back({Vec3(a, e, b), v, Vec3(w, 0, 0), m, false});
      if (wall == 1) s.quads.push_back({Vec3(L - e, a, b), v, Vec3(0, w, 0), m, false});
      if (wall == 2) s.quads.push_back({Vec3(L - a, W - e, b), v, Vec3(-w, 0, 0), m, false});
      if (wall == 3) s.quads.push_back({Vec3(e, W - a, b), v, Vec3(0, -w, 0), m, false});
    }
  }
  // Furniture along the walls, and a pillar the path goes around.
  addBox(s, Vec3(0.9, 0.35, 0), Vec3(2.5, 1.25, 0.75), wood_m);             // table
  addBox(s, Vec3(1.4, 0.45, 0.75), Vec3(2.0, 0.5, 1.15), dark_m);           // a screen on it
  addBox(s, Vec3(L - 0.55, 1.0, 0), Vec3(L - 0.05, 2.3, 1.85), cabinet_m);  // cabinet
  addBox(s, Vec3(3.3, W - 0.45, 0), Vec3(5.3, W - 0.05, 0.85), dark_m);     // sofa
  addBox(s, Vec3(0.05, 2.6, 0), Vec3(0.45, 4.4, 1.9), wood_m);              // shelves
  for (int shelf = 1; shelf <= 3; ++shelf)
    addBox(s, Vec3(0.45, 2.6 + 0.2 * shelf, 0.45 * shelf), Vec3(0.55, 2.9 + 0.35 * shelf, 0.45 * shelf + 0.3), cabinet_m);  // books
  addBox(s, Vec3(2.85, 2.35, 0), Vec3(3.15, 2.65, H), pillar_m);                                                            // pillar in the middle
  return s;
}

Pose roomCameraPose(const RoomScene& scene, double t) {
  const double a = 2 * M_PI * t / scene.loop_s;
  // Around the pillar, 1.5-1.9 m from the room's centre, 1.0-1.1 m from the walls.
  const Vec3 c = scene.centre + Vec3(1.9 * std::cos(a), 1.5 * std::sin(a), 0);
  // The shake of a hand: sums of a few sines (1-6 Hz), millimetres and tenths of a degree.
  const auto shake = [t](double a1, double f1, double a2, double f2, double phase) {
    return a1 * std::sin(2 * M_PI * f1 * t + phase) + a2 * std::sin(2 * M_PI * f2 * t + 2 * phase);
  };
  const Vec3 centre = c + Vec3(shake(0.004, 1.3, 0.002, 4.1, 0.3), shake(0.004, 1.7, 0.002, 3.7, 1.1), 1.4 + shake(0.01, 0.4, 0.003, 2.3, 0.7));
  // Facing ahead along the walk (counter-clockwise: a + 90 deg) and 40 deg into the room: the
  // furniture ahead, the pillar and the far walls 1-4 m away.
  const double yaw = a + M_PI / 2 + 0.7 + shake(0.005, 1.1, 0.003, 5.3, 0.2);
  const double pitch = -0.2 + 0.06 * std::sin(2 * M_PI * 0.15 * t) + shake(0.004, 1.9, 0.002, 6.1, 0.5);
  const double roll = shake(0.004, 1.5, 0.002, 4.7, 0.9);
  return headingPose(yaw, pitch, roll, centre);
}

}  // namespace bench
