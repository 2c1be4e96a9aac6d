// A config file read from disk (parseConfig, config.cc, checks what it says).
#include <filesystem>

#include "src/config/config.h"
#include "src/util/error.h"
#include "src/util/text.h"

namespace bench {

RunConfig loadConfig(const std::string& path) {
  if (!std::filesystem::exists(path)) throw fileError(path, 0, "config file not found");
  // A config is a page of text; a huge file is refused before it is read into memory.
  std::error_code ec;
  const auto size = std::filesystem::file_size(path, ec);
  if (!ec && size > (4u << 20)) throw fileError(path, 0, std::to_string(size) + " bytes is not a config (at most 4 MiB)");
  return parseConfig(readFile(path), path);
}

}  // namespace bench
