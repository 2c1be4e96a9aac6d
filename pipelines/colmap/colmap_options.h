#pragma once
// The colmap pipeline's options, requirements and COLMAP's version: light, for config checks
// and planning (the pipeline itself: colmap_pipeline.h).
#include <string>

#include "pipelines/pipeline_config.h"

namespace bench {

struct ColmapOptions {
  std::string binary = "colmap";
  std::string matching = "exhaustive";  // exhaustive | sequential
  int overlap = 10;                     // sequential matching: neighbours per image
  bool quadratic_overlap = true;        // sequential matching: also neighbours at 2^k
  int max_image_size = 3200;
  int max_features = 8192;
  bool refine_intrinsics = false;
  int min_model_size = 3;

  static const OptionTable<ColmapOptions>& table();
  static ColmapOptions parse(Params& p);
};

std::string unmetRequirementOf(const ColmapOptions& opts, const Dataset& data);
nlohmann::json toolVersionsOf(const ColmapOptions& opts);
// "3.8" from `colmap -h`, or "" when COLMAP is not installed.
std::string colmapVersion(const std::string& binary = "colmap");

}  // namespace bench
