#include "pipelines/pipeline_types.h"

#include <algorithm>
#include <iterator>

#include "src/util/text.h"

namespace bench {
namespace {
// Every pipeline type, once (created by pipelines/registry.cc).
const char* const kTypes[] = {"sfm", "rgbd", "open3d", "tracker", "colmap", "vsfm", "external"};
}  // namespace

bool isKnownPipelineType(const std::string& t) { return std::find(std::begin(kTypes), std::end(kTypes), t) != std::end(kTypes); }
std::string knownPipelineTypes() { return joinNames(kTypes); }
std::vector<std::string> pipelineTypes() { return {std::begin(kTypes), std::end(kTypes)}; }

}  // namespace bench
