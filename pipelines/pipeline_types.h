#pragma once
// The pipeline types a config may name, each with its options table and its check: light, for
// config checks, planning and `bench params` (the pipelines themselves: pipelines/registry.h).
#include <memory>
#include <string>
#include <vector>

#include "pipelines/pipeline_config.h"
#include "src/util/option_table.h"
#include "src/util/params.h"

namespace bench {

bool isKnownPipelineType(const std::string& type);
std::string knownPipelineTypes();
std::vector<std::string> pipelineTypes();

// Parses and checks a pipeline's params (unknown options, wrong types and ranges are errors
// naming file:line:key), so that a config is checked before anything runs.
std::unique_ptr<PipelineConfig> checkPipeline(const std::string& type, Params params);

// A pipeline type's `params:` options, from its option table, with their defaults (`bench params`).
std::vector<OptionInfo> pipelineOptions(const std::string& type);

}  // namespace bench
