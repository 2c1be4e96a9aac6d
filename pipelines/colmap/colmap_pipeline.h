#pragma once
// COLMAP driven through its command line (Debian package `colmap`, CPU, headless): feature
// extraction with the dataset's known intrinsics, exhaustive or sequential matching, mapper,
// model conversion; registered images are mapped back to frames.
#include <string>

#include "pipelines/pipeline.h"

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

using ColmapPipeline = PipelineOf<ColmapOptions>;
template <>
void ColmapPipeline::run(const Dataset& data, const RunContext& ctx, PipelineOutput& out);
template <>
std::string ColmapPipeline::unmetRequirement(const Dataset& data) const;
template <>
nlohmann::json ColmapPipeline::toolVersions() const;

// "3.8" from `colmap -h`, or "" when COLMAP is not installed.
std::string colmapVersion(const std::string& binary = "colmap");

}  // namespace bench
