#include "datasets/synthetic/courtyard_scene.h"

#include <cmath>
#include <random>

namespace bench {

CourtyardScene makeCourtyard(std::uint32_t seed) {
  CourtyardScene s;
  s.one_sided = true;  // the facades are the insides of a closed yard, seen from within
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> U(0.0, 1.0);
  auto material = [&](const Vec3& c, double contrast) { return addMaterial(s, rng, c, contrast); };
  const int ground_m = material({0.50, 0.47, 0.42}, 0.9);
  // Each facade its own material: opposite walls must not look alike (the texture is anchored in
  // world coordinates, and opposite walls share their plane offset).
  const int wall_m[4] = {material({0.78, 0.66, 0.52}, 0.9), material({0.62, 0.68, 0.74}, 0.9), material({0.74, 0.74, 0.62}, 0.9),
                         material({0.70, 0.58, 0.62}, 0.9)};
  const int glass_m = material({0.20, 0.24, 0.28}, 0.5);
  const int reveal_m = material({0.90, 0.88, 0.84}, 0.35);

  const double X = s.half_x, Y = s.half_y, H = s.height;
  // Ground, normal up.
  s.quads.push_back({Vec3(-X, -Y, 0), Vec3(2 * X, 0, 0), Vec3(0, 2 * Y, 0), ground_m, false});

  // A facade: from corner O along the unit direction U for `length`, up to H; its normal U x Z
  // points into the yard. Windows in two rows, recessed by `depth`, with their four reveals.
  const Vec3 Z(0, 0, 1);
  auto facade = [&](const Vec3& O, const Vec3& Udir, double length, int material) {
    const Vec3 n = Udir.cross(Z);
    const double win_w = 1.3, win_h = 1.7, depth = 0.3;
    const int columns = static_cast<int>(length / 4.0);
    const double rows[2] = {1.1 + 0.3 * U(rng), 4.6 + 0.4 * U(rng)};  // sill heights
    std::vector<double> col;                                          // left edges of the windows
    for (int c = 0; c < columns; ++c) col.push_back((c + 0.5) * length / columns - win_w / 2 + (U(rng) - 0.5) * 0.6);
    auto rect = [&](double a0, double a1, double b0, double b1, double back, int mat) {
      if (a1 - a0 <= 1e-9 || b1 - b0 <= 1e-9) return;
      s.quads.push_back({O + a0 * Udir + b0 * Z - back * n, (a1 - a0) * Udir, (b1 - b0) * Z, mat, false});
    };
    // The wall around the windows: bands below, between and above the rows, and the pieces
    // between the windows within each row.
    rect(0, length, 0, rows[0], 0, material);
    rect(0, length, rows[0] + win_h, rows[1], 0, material);
    rect(0, length, rows[1] + win_h, H, 0, material);
    for (const double b0 : rows) {
      const double b1 = b0 + win_h;
      double a = 0;
      for (const double a0 : col) {
        const double a1 = a0 + win_w;
        rect(a, a0, b0, b1, 0, material);
        a = a1;
        rect(a0, a1, b0, b1, depth, glass_m);  // the pane, recessed, facing the yard
        const Vec3 base = O + a0 * Udir + b0 * Z - depth * n;
        // Reveals, each facing into the opening: left (+U), right (-U), sill (+Z), head (-Z).
        s.quads.push_back({base, win_h * Z, depth * n, reveal_m, false});
        s.quads.push_back({base + win_w * Udir, depth * n, win_h * Z, reveal_m, false});
        s.quads.push_back({base, depth * n, win_w * Udir, reveal_m, false});
        s.quads.push_back({base + win_h * Z, win_w * Udir, depth * n, reveal_m, false});
      }
      rect(a, length, b0, b1, 0, material);
    }
  };
  facade(Vec3(-X, Y, 0), Vec3(1, 0, 0), 2 * X, wall_m[0]);   // north wall, facing south
  facade(Vec3(X, Y, 0), Vec3(0, -1, 0), 2 * Y, wall_m[1]);   // east wall, facing west
  facade(Vec3(X, -Y, 0), Vec3(-1, 0, 0), 2 * X, wall_m[2]);  // south wall, facing north
  facade(Vec3(-X, -Y, 0), Vec3(0, 1, 0), 2 * Y, wall_m[3]);  // west wall, facing east
  // Planters along the walls: boxes (four sides and a top, facing out) that stand in front of
  // the facades, so that no view is one plane.
  const int planter_m = material({0.45, 0.52, 0.38}, 0.9);
  auto box = [&](const Vec3& lo, const Vec3& size) {
    const Vec3 ex(size.x(), 0, 0), ey(0, size.y(), 0), ez(0, 0, size.z());
    s.quads.push_back({lo, ez, ey, planter_m, false});       // x = lo, normal -x
    s.quads.push_back({lo + ex, ey, ez, planter_m, false});  // x = hi, normal +x
    s.quads.push_back({lo, ex, ez, planter_m, false});       // y = lo, normal -y
    s.quads.push_back({lo + ey, ez, ex, planter_m, false});  // y = hi, normal +y
    s.quads.push_back({lo + ez, ex, ey, planter_m, false});  // top, normal +z
  };
  for (int k = 0; k < 12; ++k) {
    const double w = 1.0 + 0.8 * U(rng), h = 0.6 + 0.6 * U(rng), gap = 0.8 + 1.5 * U(rng);
    const double t = U(rng) * 0.8 - 0.4;  // along the wall, a share of its length from the middle
    const Vec3 size(w, w, h);
    switch (k % 4) {
      case 0:
        box(Vec3(t * 2 * X - w / 2, Y - gap - w, 0), size);
        break;
      case 1:
        box(Vec3(X - gap - w, t * 2 * Y - w / 2, 0), size);
        break;
      case 2:
        box(Vec3(t * 2 * X - w / 2, -Y + gap, 0), size);
        break;
      default:
        box(Vec3(-X + gap, t * 2 * Y - w / 2, 0), size);
        break;
    }
  }
  return s;
}

Pose courtyardCameraPose(const CourtyardScene& scene, double s) {
  const double a = 2 * M_PI * s;
  const Vec3 c(scene.loop_x * std::cos(a), scene.loop_y * std::sin(a), 1.6 + 0.15 * std::sin(3 * a));
  // Outwards (the heading wobbles about the radial direction), a little up, slightly rolled.
  const double yaw = a + 0.1 * std::sin(3 * a);
  const double pitch = 0.1 + 0.05 * std::sin(2 * a + 1.0);
  const double roll = 0.03 * std::sin(4 * a);
  return headingPose(yaw, pitch, roll, c);
}

}  // namespace bench
