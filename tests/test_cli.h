#pragma once
// Running the bench binary from a test: its exit code and everything it printed.
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "src/util/subprocess.h"
#include "src/util/text.h"

namespace bench {

struct CliRun {
  int code;
  std::string output;
};

// `env`: VAR=value settings for the child only (e.g. PATH=...), through /usr/bin/env.
inline CliRun bench(const std::vector<std::string>& args, const std::string& log, const std::vector<std::string>& env = {}) {
  std::vector<std::string> argv;
  if (!env.empty()) {
    argv.push_back("/usr/bin/env");
    argv.insert(argv.end(), env.begin(), env.end());
  }
  argv.push_back(BENCH_EXE);
  argv.insert(argv.end(), args.begin(), args.end());
  std::filesystem::remove(log);
  const int code = runCommand(argv, log);
  return {code, readFile(log)};
}

// A run folder's metrics.json.
inline nlohmann::json metrics(const std::string& dir) { return nlohmann::json::parse(readFile(dir + "/metrics.json")); }

}  // namespace bench
