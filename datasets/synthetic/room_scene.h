#pragma once
// The synthetic room (#46's RGB-D scene): a furnished room — walls with posters, a table with a
// dark screen on it, a cabinet, shelves, a dark sofa and a pillar that hides what is behind it —
// walked around by a hand-held camera (the default recording twice: every part is seen again,
// loops), looking ahead and into the room at the furniture and walls 1-5 m away. Its depth is made by the Kinect model
// (datasets/synthetic/kinect_depth.h). Geometry only; no I/O. World frame: the floor's corner at
// the origin, x along the room, y across, z up (metres).
#include <cstdint>

#include "datasets/synthetic/quad_scene.h"

namespace bench {

struct RoomScene : QuadScene {
  double length = 6.0, width = 5.0, height = 2.7;
  Vec3 centre = Vec3(3.0, 2.5, 0.0);  // the path's centre, on the floor
  double loop_s = 10.0;               // seconds of walk for one loop (36 deg/s about the centre)
};

// The room, its furniture's materials and the posters' places deterministic for a seed.
RoomScene makeRoom(std::uint32_t seed);

// Camera-to-world pose at `t` seconds of the walk: loops of `loop_s` seconds on an ellipse about
// the room's centre (the default 600 frames at 30 Hz walk it twice), facing ahead and into the
// room, at about 1.4 m, with the shake of a hand (millimetres and tenths of a degree at 1-6 Hz).
// OpenCV camera axes.
Pose roomCameraPose(const RoomScene& scene, double t);

}  // namespace bench
