#include "pipelines/pipeline_types.h"

namespace bench {

bool isKnownPipelineType(const std::string& t) { return t == "colmap" || t == "external" || t == "sfm" || t == "rgbd" || t == "tracker"; }
std::string knownPipelineTypes() { return "sfm, rgbd, tracker, colmap, external"; }

}  // namespace bench
