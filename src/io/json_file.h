#pragma once
// A JSON file read whole (manifests, metrics, specs): a missing file or invalid JSON is an error
// naming the file.
#include <nlohmann/json.hpp>
#include <string>

namespace bench {

nlohmann::json readJsonFile(const std::string& path);
// A JSON library error in our words: its "[json.exception.parse_error.101] " prefix dropped.
std::string jsonProblem(const nlohmann::json::exception& e);
// JSON as every file of the harness holds it: invalid UTF-8 in a string (a program's output, a
// file name) written as U+FFFD instead of making the value unwritable.
std::string jsonText(const nlohmann::json& j, int indent = 2);
// jsonText and a line break, written atomically (src/io/atomic_file.h).
void writeJsonFile(const std::string& path, const nlohmann::json& j, int indent = 2);

}  // namespace bench
