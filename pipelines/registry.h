#pragma once
// The pipelines themselves by type name, for the cell's process that runs one. Creating a
// pipeline checks its parameters as checkPipeline does (pipelines/pipeline_types.h).
#include <memory>
#include <string>

#include "pipelines/pipeline.h"
#include "pipelines/pipeline_types.h"

namespace bench {

std::unique_ptr<Pipeline> createPipeline(const std::string& type, Params params);

}  // namespace bench
