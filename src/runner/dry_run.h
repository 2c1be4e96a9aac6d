#pragma once
// `bench run --dry-run`: what a matrix would run, written nowhere — the estimate of its time from
// earlier runs and the executor's plan (the local run list, the SLURM job script), after the
// config's pipelines are checked and what they need of the datasets there are (a synthetic one
// made before) is checked. Light: the datasets' files are read, never their pixels, and no
// pipeline is made (`bench` runs it without loading OpenCV, Ceres, PCL or ViSP).
#include <string>

#include "src/config/config.h"
#include "src/runner/run_options.h"

namespace bench {

std::string dryRunMatrix(const RunConfig& cfg, const RunOptions& opt);

}  // namespace bench
