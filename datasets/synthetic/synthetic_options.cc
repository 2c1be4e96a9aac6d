#include "datasets/synthetic/synthetic_options.h"

#include <limits>

#include "src/util/error.h"

namespace bench {
namespace {
constexpr int kGeneratorVersion = 4;
// Bumped whenever the courtyard's geometry, texture or camera path changes: its datasets made
// before then are not taken for the same data (the corridor's is kGeneratorVersion).
constexpr int kCourtyardVersion = 1;
constexpr int kRingVersion = 2;  // the ring's, likewise (2: each side its own texture window)
constexpr int kRoomVersion = 1;  // the room's, likewise
const char* const kRingKeys[] = {"ring_object_size", "ring_texture", "ring_spacing"};
}  // namespace

SyntheticOptions SyntheticOptions::defaultsFor(const std::string& scene) {
  SyntheticOptions o;
  o.scene = scene;
  if (scene == "courtyard") {
    o.frames = 30;
    o.width = 1920;
    o.height = 1280;
  } else if (scene == "ring") {
    o.frames = 16;
    o.width = 640;
    o.height = 480;
    o.focal = 1500;
  } else if (scene == "room") {
    // 20 s of a hand-held walk at 30 Hz (two loops, about 36 deg/s), a Kinect's colour camera
    // (f 525 at 640x480) with its IR camera 2.5 cm to the right, unregistered.
    o.frames = 600;
    o.depth_model = "kinect";
    o.depth_offset_x = 0.025;
  } else if (scene != "corridor") {
    throw Error("'synthetic.scene' must be corridor, courtyard, ring or room, not '" + scene + "'");
  }
  return o;
}

const OptionTable<SyntheticOptions>& SyntheticOptions::table() {
  using O = SyntheticOptions;
  static const OptionTable<O> t =
      OptionTable<O>()
          .choice("scene", &O::scene, {"corridor", "courtyard", "ring", "room"},
                  "corridor: a walk down a corridor with doors (RGB-D, door model); courtyard: one loop inside a yard of windowed facades "
                  "(30 views of 1920x1280 by default); ring: an object on a turntable, views on a circle around it (16 of 640x480, "
                  "focal 1500 by default); room: a furnished room walked around twice, hand-held (600 frames at 30 Hz, Kinect depth "
                  "from an IR camera 2.5 cm right of the colour camera by default)")
          .integer("frames", &O::frames, 2, 100000, "images rendered along the scene's camera path")
          .integer("width", &O::width, 32, 8192, "image width", "px")
          .integer("height", &O::height, 32, 8192, "image height", "px")
          .number("fps", &O::fps, 0, kInf, true, "frame rate of the time stamps", "Hz")
          .number("focal", &O::focal, 0, kInf, true, "focal length for a 640-pixel-wide image (scaled with width)", "px")
          .whole("seed", &O::seed, "the scene's materials and layout, and the noise")
          .number("image_noise", &O::image_noise, 0, kInf, false, "Gaussian image noise (sigma)", "grey levels")
          .number("depth_noise", &O::depth_noise, 0, kInf, false, "Gaussian depth noise at 1 m (sigma; grows with depth squared)", "m")
          .choice("depth_model", &O::depth_model, {"gaussian", "kinect"},
                  "gaussian: exact depth plus depth_noise; kinect: a structured-light sensor's (disparity noise and 1/8-pixel steps, "
                  "so errors and steps grow with z^2; no reading in the projector's shadow, at grazing angles, on dark surfaces; "
                  "flicker at depth edges; datasets/synthetic/kinect_depth.h)")
          .number("depth_offset_x", &O::depth_offset_x, -1, 1, false,
                  "the depth camera's position right of the colour camera (same orientation and intrinsics): depth is rendered from "
                  "there and not registered to colour, as a Kinect's (0: registered)",
                  "m")
          .number("depth_offset_y", &O::depth_offset_y, -1, 1, false, "the depth camera's position below the colour camera (see depth_offset_x)", "m")
          .number("depth_offset_z", &O::depth_offset_z, -1, 1, false, "the depth camera's position ahead of the colour camera (see depth_offset_x)",
                  "m")
          .number("ring_object_size", &O::ring_object_size, 0.01, 100, false,
                  "ring: the object's width (the cameras stand where it fills about 80 % of the image's height)", "m")
          .number("ring_texture", &O::ring_texture, 0, 1, false,
                  "ring: the object's texture contrast (0.9 as the other scenes; 0.1: weakly textured)")
          .number("ring_spacing", &O::ring_spacing, 0, 120, false, "ring: the angle between neighbouring views (0: a full circle, 360 / frames)",
                  "deg");
  return t;
}

SyntheticOptions SyntheticOptions::read(Params& p) {
  SyntheticOptions o = defaultsFor(p.choice("scene", "corridor", {"corridor", "courtyard", "ring", "room"}));
  table().read(p, o);
  return o;
}

void SyntheticOptions::validate(const std::string& where) const {
  const std::string problem = table().problem(*this);
  if (!problem.empty()) throw Error(where + "synthetic." + problem);
  if (depth_model == "kinect" && depth_noise > 0)
    throw Error(where + "synthetic.depth_noise: the gaussian model's; depth_model: kinect has its own noise (set depth_model: gaussian)");
  if (scene != "ring") {  // an option of another scene is a mistake, not silently ignored
    const nlohmann::json j = table().toJson(*this), d = table().toJson(SyntheticOptions());
    for (const char* k : kRingKeys)
      if (j[k] != d[k]) throw Error(where + "synthetic." + k + ": only for scene: ring (this one is " + scene + ")");
  }
}

nlohmann::json SyntheticOptions::toJson() const {
  nlohmann::json j = table().toJson(*this);
  j["generator_version"] = kGeneratorVersion;
  // The corridor's JSON (its datasets' identity and generation marker) stays what it was before
  // there were other scenes: its data is not regenerated, nor its results rerun.
  // Nor does an option added since change it while it is at its default.
  for (const char* k : {"depth_offset_x", "depth_offset_y", "depth_offset_z"})
    if (j.value(k, 0.0) == 0.0) j.erase(k);
  if (depth_model == "gaussian") j.erase("depth_model");
  if (scene != "ring")
    for (const char* k : kRingKeys) j.erase(k);
  if (scene == "corridor")
    j.erase("scene");
  else
    j["scene_version"] = scene == "ring" ? kRingVersion : scene == "room" ? kRoomVersion : kCourtyardVersion;
  return j;
}

SyntheticOptions SyntheticOptions::fromJson(const nlohmann::json& j) {
  nlohmann::json options = j;
  options.erase("generator_version");
  options.erase("scene_version");
  Params p(options, "synthetic");
  SyntheticOptions o = read(p);
  p.finish();
  return o;
}

}  // namespace bench
