// The config as `bench` reads it: pipeline parameters are validated by creating each pipeline
// once (unknown options, wrong types and ranges fail with their line).
#include <filesystem>

#include "pipelines/registry.h"
#include "src/config/config.h"
#include "src/util/error.h"
#include "src/util/text.h"

namespace bench {

RunConfig parseConfig(const std::string& text, const std::string& file) {
  return parseConfigWith(text, file, [](const std::string& type, Params params) { createPipeline(type, std::move(params)); });
}

RunConfig loadConfig(const std::string& path) {
  if (!std::filesystem::exists(path)) throw Error(path + ": config file not found");
  return parseConfig(readFile(path), path);
}

}  // namespace bench
