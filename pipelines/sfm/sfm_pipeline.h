#pragma once
// The in-house monocular baseline of the comparison paper, in C++: in-house SURF, FLANN
// matching, five-point + MSAC verification, incremental reconstruction with Ceres bundle
// adjustment. Outputs the trajectory, a sparse coloured cloud and the model in COLMAP text
// format (work/model/) so it opens in COLMAP's GUI.
#include "pipelines/pipeline.h"
#include "pipelines/sfm/sfm_options.h"
#include "src/features/guided_matching.h"
#include "src/features/matching.h"
#include "src/features/patch_refine.h"
#include "src/features/surf.h"
#include "src/sfm/incremental.h"
#include "src/util/option_table.h"

namespace bench {

void runPipeline(const SfmOptions& opts, const Dataset& data, const RunContext& ctx, PipelineOutput& out);

}  // namespace bench
