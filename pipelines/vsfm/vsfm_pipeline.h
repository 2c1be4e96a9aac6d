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
#include "pipelines/vsfm/vsfm_options.h"

namespace bench {

void runPipeline(const VsfmOptions& opts, const Dataset& data, const RunContext& ctx, PipelineOutput& out);

}  // namespace bench
