#pragma once
// Pipeline types by name. Creating a pipeline validates its parameters (unknown options and
// wrong types are errors), so a config is checked before anything runs.
#include <memory>
#include <string>

#include "pipelines/pipeline.h"
#include "pipelines/pipeline_types.h"

namespace bench {

std::unique_ptr<Pipeline> createPipeline(const std::string& type, Params params);

}  // namespace bench
