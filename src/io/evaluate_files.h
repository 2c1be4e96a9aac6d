#pragma once
// The evaluation of two trajectory files, as `bench eval --gt --est` does it and as the Python
// module's evaluate() does it (python/bindings): both files read at once, poses matched by index
// when either has no stamps, then the caller's options, the evaluator, and its JSON. One place,
// so that the two give the same figures.
#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "src/core/evaluate.h"

namespace bench {

struct TrajectoryFile {
  std::string path;
  std::string format = "auto";  // parseTrajectoryFormat's names
  std::string times;            // a times file (KITTI poses), or ""
};

struct FilesEvaluation {
  EvalOptions options;  // as evaluated
  EvalResult result;
  std::vector<std::string> warnings;  // "FILE has N repeated timestamps (kept, ...)"
};

// `configure` sets the caller's options over the defaults (after the index association when a
// file has no stamps). An evaluation that cannot be made is an Error naming both files.
FilesEvaluation evaluateFiles(const TrajectoryFile& gt, const TrajectoryFile& est, const std::function<void(EvalOptions&)>& configure);

}  // namespace bench
