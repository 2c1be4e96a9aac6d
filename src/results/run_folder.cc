#include "src/results/run_folder.h"

#include <filesystem>

#include "src/io/json_file.h"
#include "src/util/text.h"

namespace bench {
namespace fs = std::filesystem;

std::vector<RunFolder> listRunFolders(const std::string& run_dir) {
  std::vector<RunFolder> out;
  const fs::path runs = fs::path(run_dir) / "runs";
  if (!fs::is_directory(runs)) return out;
  for (const auto& d : fs::directory_iterator(runs)) {
    if (!d.is_directory()) continue;
    for (const auto& p : fs::directory_iterator(d.path())) {
      if (!p.is_directory()) continue;
      for (const auto& r : fs::directory_iterator(p.path())) {
        const std::string name = r.path().filename().string();
        if (!r.is_directory() || !startsWith(name, "rep-") || name.find(".partial") != std::string::npos) continue;
        out.push_back({d.path().filename().string(), p.path().filename().string(), name, r.path().string()});
      }
    }
  }
  return out;
}

RunState runState(const std::string& dir) {
  RunState s;
  s.exists = fs::exists(dir);
  const fs::path m = fs::path(dir) / "metrics.json";
  if (!s.exists || !fs::exists(m)) return s;
  try {
    const nlohmann::json j = readJsonFile(m.string());
    s.readable = j.is_object();
    s.ok = s.readable && j.value("status", "") == "ok";
    if (s.readable && j.contains("identity")) s.identity = j["identity"];
  } catch (const std::exception&) {
  }
  return s;
}

bool runSucceeded(const std::string& dir) { return runState(dir).ok; }

}  // namespace bench
