#pragma once
// Pipeline types by name. Creating a pipeline validates its parameters (unknown options and
// wrong types are errors), so a config is checked before anything runs.
#include <memory>
#include <string>
#include <vector>

#include "pipelines/pipeline.h"
#include "pipelines/pipeline_types.h"

namespace bench {

std::unique_ptr<Pipeline> createPipeline(const std::string& type, Params params);

// A pipeline type's `params:` options, from its option table, with their defaults (`bench params`).
std::vector<OptionInfo> pipelineOptions(const std::string& type);

}  // namespace bench
