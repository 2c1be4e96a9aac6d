#pragma once
// A results folder as the harness writes it: OUTPUT/NAME/{manifest.json, runs/DATASET/PIPELINE/rep-K}
// with each run's metrics.json (ok or failed, with its identity). What the runner writes and the
// report, the results database and the history read; nothing here runs or evaluates anything.
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace bench {

// The run folders found under RUN_DIR/runs (finished or failed; partial folders left out).
struct RunFolder {
  std::string dataset, pipeline, name, path;  // name: rep-K
};
std::vector<RunFolder> listRunFolders(const std::string& run_dir);

// What a run folder holds: nothing, a readable metrics.json (ok or failed, with its identity),
// or a metrics.json that cannot be read.
struct RunState {
  bool exists = false, readable = false, ok = false;
  nlohmann::json identity;  // null when not recorded
};
RunState runState(const std::string& dir);
// True when the run folder holds a metrics.json with status "ok".
bool runSucceeded(const std::string& dir);

}  // namespace bench
