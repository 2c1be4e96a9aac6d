#include "pipelines/colmap/colmap_options.h"

#include <regex>

#include "src/util/subprocess.h"

namespace bench {

const OptionTable<ColmapOptions>& ColmapOptions::table() {
  using O = ColmapOptions;
  static const OptionTable<O> t =
      OptionTable<O>()
          .text("binary", &O::binary, "the colmap executable (a name on PATH or a path)")
          .choice("matching", &O::matching, {"exhaustive", "sequential"}, "COLMAP's exhaustive_matcher or sequential_matcher")
          .integer("overlap", &O::overlap, 1, kNoMax, "sequential matching: following images matched with each")
          .boolean("quadratic_overlap", &O::quadratic_overlap, "sequential matching: also the images 2^k ahead")
          .integer("max_image_size", &O::max_image_size, 100, kNoMax, "SIFT extraction: images are downscaled to at most this size", "px")
          .integer("max_features", &O::max_features, 100, kNoMax, "SIFT extraction: features per image")
          .boolean("refine_intrinsics", &O::refine_intrinsics,
                   "let the mapper refine focal length and principal point (off: the dataset's calibration is kept)")
          .integer("min_model_size", &O::min_model_size, 2, kNoMax, "the mapper's smallest model (registered images)");
  return t;
}

ColmapOptions ColmapOptions::parse(Params& p) { return table().parsed(p); }

std::string colmapVersion(const std::string& binary) {
  const std::string out = captureCommand({binary, "-h"}, 4096);
  std::smatch m;
  if (std::regex_search(out, m, std::regex("COLMAP ([0-9][0-9.]*)"))) return m[1];
  return "";
}

nlohmann::json toolVersionsOf(const ColmapOptions& opts) { return {{"colmap", colmapVersion(opts.binary)}}; }

std::string unmetRequirementOf(const ColmapOptions& opts, const Dataset& data) {
  if (data.perFrameIntrinsics())
    return "dataset '" + data.name +
           "' has images with intrinsics of their own; the colmap pipeline passes one known camera to COLMAP "
           "(per-image cameras are not passed yet)";
  if (data.frames.size() < 2) return "dataset '" + data.name + "' has fewer than two frames: COLMAP needs at least two images";
  return "";
}

}  // namespace bench
