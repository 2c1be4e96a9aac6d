#pragma once
// What a config says about one dataset. Validates itself; travels to pipeline processes as JSON.
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "datasets/perturbation.h"
#include "datasets/synthetic/synthetic_options.h"

namespace bench {

struct DatasetSpec {
  std::string name;
  std::string type;    // tum | strecha | 7scenes | eth3d | castle | synthetic
  std::string path;    // dataset root (for synthetic: where it is generated)
  std::string source;  // the catalogue entry the data comes from (datasets/catalog.yaml), or ""
  long first = 0;      // first frame (position in the dataset's own order)
  long last = -1;      // last frame, inclusive; -1 = to the end
  long stride = 1;
  double resize = 1.0;
  std::optional<std::array<double, 4>> intrinsics;  // fx fy cx cy, overrides the dataset's
  double max_diff = 0.02;                           // TUM: association of rgb/depth/ground truth, seconds
  std::string reference_mesh, model;                // optional overrides
  // The model's frame to the dataset's world frame, for reference_mesh and model:
  // tx ty tz qx qy qz qw (as a TUM pose).
  std::optional<std::array<double, 7>> model_transform;
  // Geodetic origin and heading of the dataset's local frame: lat, lon (deg), height (m), yaw (deg).
  std::optional<std::array<double, 4>> georef;
  SyntheticOptions synthetic;  // type synthetic only
  // Applied on load (datasets/perturbation.h); none by default.
  Perturbation perturb;
  // A copy made by the config's `perturb:`: the dataset it was made from and its level on each
  // axis of the family (axis -> level; the unperturbed copy has every axis at its identity).
  // Report data only: not part of a run's identity (adding an axis keeps the others' runs).
  std::string perturb_base;
  nlohmann::json perturb_levels;

  // Throws bench::Error naming the offending key.
  void validate() const;
  nlohmann::json toJson() const;
  // toJson without the report-only family data: what a run's identity hashes.
  nlohmann::json identityJson() const;
  static DatasetSpec fromJson(const nlohmann::json& j);
};

}  // namespace bench
