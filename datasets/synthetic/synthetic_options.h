#pragma once
// The synthetic corridor's options (a config's `synthetic:` block, `bench synth`'s flags): they
// travel in specs as JSON and mark a generated folder (synthetic.json).
#include <nlohmann/json.hpp>
#include <string>

namespace bench {

struct SyntheticOptions {
  int frames = 120;
  int width = 640;
  int height = 480;
  double fps = 30.0;
  double focal = 525.0;  // pixels, for 640 wide (scaled with width)
  unsigned seed = 1;
  double image_noise = 0.0;  // Gaussian, grey levels (sigma)
  double depth_noise = 0.0;  // Gaussian, metres at 1 m depth (grows with depth squared)

  void validate(const std::string& where) const;  // throws bench::Error naming the key
  nlohmann::json toJson() const;
  static SyntheticOptions fromJson(const nlohmann::json& j);
};

}  // namespace bench
