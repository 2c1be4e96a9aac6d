#pragma once
// Perturbations of a dataset's input, applied on load and never written into the dataset's
// folder: image noise, blur and brightness, depth noise, dropped frames, a lower resolution.
// Deterministic from a seed (and the frame's number), so every pipeline and every repeat sees
// the same perturbed data (the images themselves: perturb_images.h). One table (perturbAxes) declares the axes: the config's parser,
// its checks and docs/data.md's list come from it.
#include <nlohmann/json.hpp>
#include <cstdint>
#include <string>
#include <vector>

namespace bench {

struct Perturbation {
  double image_noise = 0;  // Gaussian, grey levels (sigma), the same field on every colour channel
  double blur = 0;         // Gaussian blur, sigma in pixels of the image as loaded
  double brightness = 1;   // intensities multiplied by this, then clipped to 0..255
  double depth_noise = 0;  // Gaussian, metres at 1 m depth (grows with depth squared)
  double drop_frames = 0;  // share of the frames left out, chosen at random; the kept keep their stamps
  double resolution = 1;   // images, depth and K scaled by this (on top of `resize`)
  unsigned seed = 0;       // the config's seed

  bool any() const;  // some axis away from its identity
  bool changesImages() const { return image_noise > 0 || blur > 0 || brightness != 1; }
  bool changesDepth() const { return depth_noise > 0; }
  // The axes away from their identity, and the seed; {} when none.
  nlohmann::json toJson() const;
  static Perturbation fromJson(const nlohmann::json& j);
  // Sets axis `name` to `level`; "" when accepted, else what is wrong with it.
  std::string set(const std::string& name, double level);
};

struct PerturbAxis {
  const char* name;
  double Perturbation::*field;
  double identity;  // the level that changes nothing
  double lo, hi;    // accepted levels
  bool lo_open;     // lo itself is refused
  const char* what;
};
const std::vector<PerturbAxis>& perturbAxes();
const PerturbAxis* findPerturbAxis(const std::string& name);
std::string perturbAxisNames();  // "image_noise, blur, ..."

// The seed of the generator for (frame, use): the same numbers whatever else was loaded.
std::uint64_t perturbationSeed(const Perturbation& p, std::uint64_t frame, std::uint64_t use);
// Positions (0..n-1, ascending) kept when round(drop_frames * n) of n frames are dropped at
// random; at least two are kept.
std::vector<std::size_t> keptFrames(std::size_t n, const Perturbation& p);

// A dataset's perturbed copies: `axes` maps axis -> [levels]. `grid`: every combination; else
// each axis alone, the others at their identity (the robustness curves). Each result lists every
// axis of `axes` with its level; a level list that holds an axis' identity gives the unperturbed
// dataset once. Throws OptionError(AXIS, "AXIS: ...") for an unknown axis or a bad level.
std::vector<nlohmann::json> perturbationLevels(const nlohmann::json& axes, bool grid);
// The copy's name: `base` when every level is the identity, else base[axis=level,...] with the
// perturbed axes in name order.
std::string perturbationName(const std::string& base, const nlohmann::json& levels);

}  // namespace bench
