#include "pipelines/pipeline_types.h"

namespace bench {
namespace {
// Every pipeline type, once (created by pipelines/registry.cc).
const char* const kTypes[] = {"sfm", "rgbd", "tracker", "colmap", "vsfm", "external"};
}  // namespace

bool isKnownPipelineType(const std::string& t) {
  for (const char* k : kTypes)
    if (t == k) return true;
  return false;
}

std::string knownPipelineTypes() {
  std::string s;
  for (const char* k : kTypes) s += (s.empty() ? "" : ", ") + std::string(k);
  return s;
}

}  // namespace bench
