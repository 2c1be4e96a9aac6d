#include "src/io/json_file.h"

#include "src/util/error.h"
#include "src/util/text.h"

namespace bench {

nlohmann::json readJsonFile(const std::string& path) {
  const std::string text = readFile(path);
  try {
    return nlohmann::json::parse(text);
  } catch (const nlohmann::json::parse_error& e) {
    throw fileError(path, 0, std::string("not valid JSON: ") + e.what());
  }
}

}  // namespace bench
