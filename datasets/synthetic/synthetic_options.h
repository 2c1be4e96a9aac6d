#pragma once
// The synthetic scenes' options (a config's `synthetic:` block, `bench synth`'s flags): they
// travel in specs as JSON and mark a generated folder (synthetic.json).
#include <nlohmann/json.hpp>
#include <string>

#include "src/util/option_table.h"

namespace bench {

struct SyntheticOptions {
  // corridor: the embedded default (a walk down a corridor with doors, RGB-D, a door model);
  // courtyard: the loop-heavy SfM scene (one loop inside a yard of windowed facades, few wide-
  // baseline high-resolution views; defaults of its own); ring: an object on a turntable seen
  // from a circle of wide-baseline small images (16 views of 640x480, focal 1500); room: a
  // furnished room walked around twice, hand-held, with Kinect-like depth (RGB-D, loops).
  std::string scene = "corridor";
  int frames = 120;
  int width = 640;
  int height = 480;
  double fps = 30.0;
  double focal = 525.0;  // pixels, for 640 wide (scaled with width)
  unsigned seed = 1;
  double image_noise = 0.0;  // Gaussian, grey levels (sigma)
  double depth_noise = 0.0;  // Gaussian, metres at 1 m depth (grows with depth squared)
  // gaussian: depth_noise alone; kinect: a structured-light sensor's depth
  // (datasets/synthetic/kinect_depth.h: disparity noise and steps, projector shadows, holes at
  // grazing angles and on dark surfaces, flicker at edges). The room's default is kinect.
  std::string depth_model = "gaussian";
  // Where the depth camera sits in the colour camera's frame (metres; same orientation and
  // intrinsics): depth is rendered from there and stored as that camera sees it, not registered to
  // colour (as 7-Scenes' Kinect depth). Zero: depth registered to colour.
  double depth_offset_x = 0.0, depth_offset_y = 0.0, depth_offset_z = 0.0;
  // The ring (an object on a turntable): its width, its materials' contrast (the other scenes'
  // 0.9; a weakly textured object 0.1) and the angle between neighbouring views (0: a full
  // circle, 360 / frames). Only for scene: ring.
  double ring_object_size = 1.5;
  double ring_texture = 0.9;
  double ring_spacing = 0.0;

  // The defaults of a scene: the corridor's are the members' own; the courtyard's 30 views of
  // 1920x1280 (fx 1575). Throws bench::Error for an unknown scene.
  static SyntheticOptions defaultsFor(const std::string& scene);
  // Every option, once: read from a config block (the scene first: it sets the others' defaults),
  // checked, written as JSON, described by `bench params synthetic` and `bench synth --help`.
  static const OptionTable<SyntheticOptions>& table();
  static SyntheticOptions read(Params& p);
  void validate(const std::string& where) const;  // throws bench::Error naming the key
  nlohmann::json toJson() const;
  static SyntheticOptions fromJson(const nlohmann::json& j);
};

}  // namespace bench
