#pragma once
// The child side of a cell (`bench-full _cell SPEC`): loads the dataset, runs the pipeline,
// writes trajectory.txt, cloud.ply and pipeline.json beside SPEC. The one part of the runner that
// links the pipelines (OpenCV, Ceres, PCL, ViSP); the parent side is src/runner/run_cell.h.
#include <string>

namespace bench {

// Returns the process exit code.
int cellMain(const std::string& spec_path);

}  // namespace bench
