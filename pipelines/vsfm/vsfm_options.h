#pragma once
// The vsfm pipeline's options, requirements and VisualSFM's identity: light, for config checks
// and planning (the pipeline itself: vsfm_pipeline.h).
#include <string>

#include "pipelines/pipeline_config.h"

namespace bench {

struct VsfmOptions {
  std::string binary = "VisualSFM";
  // fixed: the dataset's intrinsics (+k=fx,cx,fy,cy); shared: one calibration estimated for all
  // images (+shared); free: VisualSFM's own per-image estimate.
  std::string calibration = "fixed";
  std::string extra_args;  // appended to the command line, split at spaces
  static const OptionTable<VsfmOptions>& table();
  static VsfmOptions parse(Params& p);
};

std::string unmetRequirementOf(const VsfmOptions& opts, const Dataset& data);
nlohmann::json toolVersionsOf(const VsfmOptions& opts);
// The executable `binary` names (a path, or a name looked up on PATH), or "" when there is none.
std::string findExecutable(const std::string& binary);

}  // namespace bench
