#pragma once
// A JSON file read whole (manifests, metrics, specs): a missing file or invalid JSON is an error
// naming the file.
#include <nlohmann/json.hpp>
#include <string>

namespace bench {

nlohmann::json readJsonFile(const std::string& path);

}  // namespace bench
