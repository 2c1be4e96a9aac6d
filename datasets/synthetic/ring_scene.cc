#include "datasets/synthetic/ring_scene.h"

#include <cmath>
#include <random>

namespace bench {
namespace {

// A closed prism of `sides` faces about the vertical line through `centre` (its base), of
// circumradius `radius` and `height`, turned by `turn` radians; sides facing out, caps (fans of
// triangles) up and down. Its sides face every direction around: views a step apart see the
// same faces turned, as on a real object, not a box's four. Each side its own window of the
// material's texture (`shifts`), the caps one continuous surface.
void addPrism(QuadScene& s, const Vec3& centre, double radius, double height, int sides, double turn, int material, std::mt19937& shifts) {
  std::uniform_real_distribution<double> W(0.0, 50.0);
  const Vec3 up(0, 0, height);
  for (int k = 0; k < sides; ++k) {
    const double a0 = turn + 2 * M_PI * k / sides, a1 = turn + 2 * M_PI * (k + 1) / sides;
    const Vec3 p0 = centre + radius * Vec3(std::cos(a0), std::sin(a0), 0), p1 = centre + radius * Vec3(std::cos(a1), std::sin(a1), 0);
    Quad side{p0, p1 - p0, up, material, false};  // normal outwards
    side.texture_u = W(shifts);
    side.texture_v = W(shifts);
    s.quads.push_back(side);
    s.quads.push_back({centre + up, p0 - centre, p1 - centre, material, false, true});  // top, normal up
    s.quads.push_back({centre, p1 - centre, p0 - centre, material, false, true});       // bottom, normal down
  }
}

}  // namespace

RingScene makeRing(std::uint32_t seed, double size, double texture, double spacing_rad, double focal, int height) {
  RingScene s;
  s.one_sided = true;  // closed solids seen from outside
  s.size = size;
  s.spacing = spacing_rad;
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> U(0.0, 1.0);
  std::mt19937 shifts(seed ^ 0x5bd1e995u);  // the sides' texture windows, apart from the geometry's draws
  auto material = [&](const Vec3& c) { return addMaterial(s, rng, c, texture); };
  const double R = size / 2;
  const double plinth_h = 0.08 * size, column_h = (0.44 + 0.04 * U(rng)) * size, roof_h = 0.07 * size, lantern_h = 0.15 * size;
  const int stone = material({0.80, 0.74, 0.62}), column_m = material({0.74, 0.72, 0.66}), cella_m = material({0.70, 0.60, 0.52}),
            roof_m = material({0.64, 0.58, 0.56});
  // A temple of prisms, none like another (a symmetric object would make views a turn apart look
  // alike): the plinth, columns at uneven angles, radii, widths and heights, the cella off the
  // centre, the roof on the columns, a lantern off the roof's centre, and blocks standing on the plinth.
  addPrism(s, Vec3::Zero(), R, plinth_h, 11, U(rng), stone, shifts);
  const int columns = 7;
  for (int k = 0; k < columns; ++k) {
    const double a = 2 * M_PI * (k + 0.35 * U(rng)) / columns, r = (0.7 + 0.15 * U(rng)) * R;
    addPrism(s, Vec3(r * std::cos(a), r * std::sin(a), plinth_h), (0.05 + 0.04 * U(rng)) * R, column_h, 5 + k % 4, U(rng), column_m, shifts);
  }
  addPrism(s, Vec3(0.12 * R * (U(rng) - 0.5), 0.12 * R * (U(rng) - 0.5), plinth_h), (0.38 + 0.08 * U(rng)) * R, (0.7 + 0.2 * U(rng)) * column_h, 7,
           U(rng), cella_m, shifts);
  for (int k = 0; k < 4; ++k) {  // blocks between the columns and the cella
    const double a = 2 * M_PI * (k + U(rng)) / 4, r = (0.55 + 0.1 * U(rng)) * R;
    addPrism(s, Vec3(r * std::cos(a), r * std::sin(a), plinth_h), (0.06 + 0.05 * U(rng)) * R, (0.15 + 0.25 * U(rng)) * size, 4 + k, U(rng), stone,
             shifts);
  }
  const double roof_z = plinth_h + column_h;
  addPrism(s, Vec3(0, 0, roof_z), 1.04 * R, roof_h, 13, U(rng), roof_m, shifts);
  addPrism(s, Vec3(0.25 * R * (U(rng) - 0.5), 0.25 * R * (U(rng) - 0.5), roof_z + roof_h), (0.35 + 0.1 * U(rng)) * R, lantern_h, 6, U(rng), stone,
           shifts);
  const double top = roof_z + roof_h + lantern_h;
  s.target = Vec3(0, 0, 0.45 * top);
  // The object's extent seen from the side at the elevation, about 80 % of the image's height.
  const double extent = std::sqrt(4 * R * R + top * top);
  s.distance = extent / (0.8 * height / focal);
  return s;
}

Pose ringCameraPose(const RingScene& scene, int i) {
  const double a = scene.spacing * i;
  // A turntable: every camera on one circle, the object's centre in view (the elevation wobbles a
  // little, as a hand-placed rig does, so that the views are not all on one cone).
  const double el = scene.elevation + 0.02 * std::sin(2.3 * i + 0.7);
  const Vec3 c = scene.target + scene.distance * Vec3(std::cos(el) * std::cos(a), std::cos(el) * std::sin(a), std::sin(el));
  const Vec3 z = (scene.target - c).normalized();
  const Vec3 x = Vec3(0, 0, -1).cross(z).normalized();  // right: down x forward
  const Vec3 y = z.cross(x);
  Mat3 R;
  R << x, y, z;
  return makePose(R, c);
}

}  // namespace bench
