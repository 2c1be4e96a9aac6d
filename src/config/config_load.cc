// The config as `bench` reads it: pipeline parameters are checked by their type's table
// (unknown options, wrong types and ranges fail with their line).
#include <filesystem>

#include "pipelines/pipeline_types.h"
#include "src/config/config.h"
#include "src/util/error.h"
#include "src/util/text.h"

namespace bench {

RunConfig parseConfig(const std::string& text, const std::string& file) {
  return parseConfigWith(text, file, [](const std::string& type, Params params) { checkPipeline(type, std::move(params)); });
}

RunConfig loadConfig(const std::string& path) {
  if (!std::filesystem::exists(path)) throw Error(path + ": config file not found");
  // A config is a page of text; a huge file is refused before it is read into memory.
  std::error_code ec;
  const auto size = std::filesystem::file_size(path, ec);
  if (!ec && size > (4u << 20)) throw Error(path + ": " + std::to_string(size) + " bytes is not a config (at most 4 MiB)");
  return parseConfig(readFile(path), path);
}

}  // namespace bench
