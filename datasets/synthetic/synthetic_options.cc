#include "datasets/synthetic/synthetic_options.h"

#include "src/util/error.h"

namespace bench {
namespace {
constexpr int kGeneratorVersion = 4;
// Bumped whenever the courtyard's geometry, texture or camera path changes: its datasets made
// before then are not taken for the same data (the corridor's is kGeneratorVersion).
constexpr int kCourtyardVersion = 1;
}  // namespace

SyntheticOptions SyntheticOptions::defaultsFor(const std::string& scene) {
  SyntheticOptions o;
  o.scene = scene;
  if (scene == "courtyard") {
    o.frames = 30;
    o.width = 1920;
    o.height = 1280;
  } else if (scene != "corridor") {
    throw Error("'synthetic.scene' must be corridor or courtyard, not '" + scene + "'");
  }
  return o;
}

void SyntheticOptions::validate(const std::string& where) const {
  if (scene != "corridor" && scene != "courtyard") throw Error(where + "'synthetic.scene' must be corridor or courtyard");
  if (frames < 2 || frames > 100000) throw Error(where + "'synthetic.frames' must be between 2 and 100000");
  if (width < 32 || height < 32 || width > 8192 || height > 8192) throw Error(where + "'synthetic.width/height' must be 32..8192");
  if (!(fps > 0)) throw Error(where + "'synthetic.fps' must be positive");
  if (!(focal > 0)) throw Error(where + "'synthetic.focal' must be positive");
  if (!(image_noise >= 0)) throw Error(where + "'synthetic.image_noise' must be >= 0");
  if (!(depth_noise >= 0)) throw Error(where + "'synthetic.depth_noise' must be >= 0");
}

nlohmann::json SyntheticOptions::toJson() const {
  nlohmann::json j = {{"frames", frames},
                      {"width", width},
                      {"height", height},
                      {"fps", fps},
                      {"focal", focal},
                      {"seed", seed},
                      {"image_noise", image_noise},
                      {"depth_noise", depth_noise},
                      {"generator_version", kGeneratorVersion}};
  // The corridor's JSON (its datasets' identity and generation marker) stays what it was before
  // there were other scenes: its data is not regenerated, nor its results rerun.
  if (scene != "corridor") {
    j["scene"] = scene;
    j["scene_version"] = kCourtyardVersion;
  }
  return j;
}

SyntheticOptions SyntheticOptions::fromJson(const nlohmann::json& j) {
  SyntheticOptions o = defaultsFor(j.value("scene", std::string("corridor")));
  o.frames = j.value("frames", o.frames);
  o.width = j.value("width", o.width);
  o.height = j.value("height", o.height);
  o.fps = j.value("fps", o.fps);
  o.focal = j.value("focal", o.focal);
  o.seed = j.value("seed", o.seed);
  o.image_noise = j.value("image_noise", o.image_noise);
  o.depth_noise = j.value("depth_noise", o.depth_noise);
  return o;
}

}  // namespace bench
