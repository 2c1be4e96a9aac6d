#pragma once
// The model-aided tracker (the model-aided tracking paper): ViSP edge tracking on the dataset's 3D
// model, aided by the RGB-D odometry when the model is lost, correcting the odometry when it is
// seen again; modes model-only, vo-only and model+vo for side-by-side comparison. Writes the
// trajectory (in the model's frame), the fused map and tracking.txt (every frame's status).
#include "pipelines/pipeline.h"
#include "pipelines/tracker/tracker_options.h"
#include "pipelines/rgbd/rgbd_pipeline.h"
#include "src/tracker/model_aided.h"
#include "src/tracker/model_tracker.h"

namespace bench {

void runPipeline(const TrackerOptions& opts, const Dataset& data, const RunContext& ctx, PipelineOutput& out);

}  // namespace bench
