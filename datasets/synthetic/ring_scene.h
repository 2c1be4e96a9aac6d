#pragma once
// The synthetic ring (#42's wide-baseline scene): a small object on a turntable — a round
// temple of prisms (plinth, columns, cella, roof, lantern) on a black background — seen by N cameras on a
// circle around it, as the small-image "sparse ring" sets are (16 views of 640x480, 22.5 deg
// apart, a long focal length). Texture strength, object size and view spacing are options, so
// that weakly textured objects and wider baselines can be made. Geometry only; no I/O.
// World frame: the object's footprint centred on the origin, z up (metres).
#include <cstdint>

#include "datasets/synthetic/quad_scene.h"

namespace bench {

struct RingScene : QuadScene {
  double size = 1.5;           // the object's width (its height about 0.8 x)
  double distance = 1.0;       // from the cameras to the object's centre
  double elevation = 0.44;     // radians above the horizon (25 deg)
  double spacing = 0.39;       // radians between neighbouring views
  Vec3 target = Vec3::Zero();  // where every camera looks
};

// `texture`: the materials' contrast (0: flat colours, 0.9: the other scenes'); `spacing_rad`
// between views; `focal` and `height` (pixels) set the distance at which the object fills about
// 80 % of the image's height. Deterministic for a seed (the parts' proportions, the materials).
RingScene makeRing(std::uint32_t seed, double size, double texture, double spacing_rad, double focal, int height);

// Camera-to-world pose of view i: on the circle at azimuth i x spacing, looking at the object.
// OpenCV camera axes (x right, y down, z forward).
Pose ringCameraPose(const RingScene& scene, int i);

}  // namespace bench
