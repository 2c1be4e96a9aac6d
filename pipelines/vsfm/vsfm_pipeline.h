#pragma once
// VisualSFM (Wu, "Towards Linear-time Incremental Structure from Motion", 3DV 2013), the
// comparison paper's best system, driven through its command line:
//   VisualSFM sfm[+shared|+k=fx,cx,fy,cy] IMAGES.txt OUT.nvm [extra args]
// It is not a Debian package: `binary:` names it (default VisualSFM on PATH); without it the run
// fails saying how to get it. The largest model of OUT.nvm is the trajectory (cameras mapped back
// to frames by image name) and its points the cloud.
#include <string>
#include <vector>

#include "pipelines/pipeline.h"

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

void runPipeline(const VsfmOptions& opts, const Dataset& data, const RunContext& ctx, PipelineOutput& out);
std::string unmetRequirementOf(const VsfmOptions& opts, const Dataset& data);
nlohmann::json toolVersionsOf(const VsfmOptions& opts);

// The executable `binary` names (a path, or a name looked up on PATH), or "" when there is none.
std::string findExecutable(const std::string& binary);

}  // namespace bench
