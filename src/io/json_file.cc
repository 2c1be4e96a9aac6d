#include "src/io/json_file.h"

#include "src/io/atomic_file.h"
#include "src/util/error.h"
#include "src/util/text.h"

namespace bench {

nlohmann::json readJsonFile(const std::string& path) {
  const std::string text = readFile(path);
  try {
    return nlohmann::json::parse(text);
  } catch (const nlohmann::json::parse_error& e) {
    throw fileError(path, 0, "not valid JSON (" + jsonProblem(e) + ")");
  }
}

std::string jsonProblem(const nlohmann::json::exception& e) {
  std::string w = e.what();
  if (startsWith(w, "[json.exception.")) {
    const std::size_t close = w.find("] ");
    if (close != std::string::npos) w = w.substr(close + 2);
  }
  return clip(w, 300);
}

std::string jsonText(const nlohmann::json& j, int indent) { return j.dump(indent, ' ', false, nlohmann::json::error_handler_t::replace); }

void writeJsonFile(const std::string& path, const nlohmann::json& j, int indent) { writeFileAtomic(path, jsonText(j, indent) + "\n"); }

}  // namespace bench
