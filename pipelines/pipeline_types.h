#pragma once
// The pipeline types a config may name (created by pipelines/registry.h).
#include <string>

namespace bench {

bool isKnownPipelineType(const std::string& type);
std::string knownPipelineTypes();

}  // namespace bench
