#pragma once
// `bench synth`: the embedded default dataset. Renders the corridor from a known trajectory into
// TUM RGB-D layout (rgb/, depth/, rgb.txt, depth.txt, groundtruth.txt, intrinsics.txt), plus the
// scene mesh (mesh.ply) and the door-frame model (doors.cao, ViSP CAO format).
#include <nlohmann/json.hpp>
#include <string>

namespace bench {

struct SyntheticOptions {
  int frames = 120;
  int width = 640;
  int height = 480;
  double fps = 30.0;
  double focal = 525.0;      // pixels, for 640 wide (scaled with width)
  unsigned seed = 1;
  double image_noise = 0.0;  // Gaussian, grey levels (sigma)
  double depth_noise = 0.0;  // Gaussian, metres at 1 m depth (grows with depth squared)

  void validate(const std::string& where) const;  // throws bench::Error naming the key
  nlohmann::json toJson() const;
  static SyntheticOptions fromJson(const nlohmann::json& j);
};

// Writes the dataset into `dir` (created). Deterministic for the options. Uses all cores. `dir`
// must be empty (or missing) or hold a synthetic dataset (synthetic.json), which is replaced;
// anything else is an error: a user's data is never overwritten.
void generateSynthetic(const std::string& dir, const SyntheticOptions& o);
// For a config's `type: synthetic`: generates into an empty (or missing) `dir`; reuses a dataset
// made with the same options; a folder with other options, or not made by bench, is an error.
void generateSyntheticIfNeeded(const std::string& dir, const SyntheticOptions& o);

}  // namespace bench
