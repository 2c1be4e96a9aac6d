#pragma once
// The pipeline types a config may name (created by pipelines/registry.h).
#include <string>
#include <vector>

namespace bench {

bool isKnownPipelineType(const std::string& type);
std::string knownPipelineTypes();
std::vector<std::string> pipelineTypes();

}  // namespace bench
