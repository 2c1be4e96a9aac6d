#include "pipelines/pipeline_types.h"

namespace bench {

bool isKnownPipelineType(const std::string& t) { return t == "colmap" || t == "external" || t == "sfm" || t == "rgbd" || t == "tracker" || t == "vsfm"; }
std::string knownPipelineTypes() { return "sfm, rgbd, tracker, colmap, vsfm, external"; }

}  // namespace bench
