#pragma once
// Before a matrix runs: its datasets read once each, and what its pipelines need of them checked
// for every pair, in one error naming every pair (a config error, before anything is locked,
// written or generated where the data is there already).
#include <map>
#include <string>

#include "datasets/dataset.h"
#include "src/config/config.h"
#include "src/runner/plan.h"

namespace bench {

// Each dataset whose type is synthetic or not as `synthetic` says, read once: into `loaded`, or
// its loader's reason into `unloadable` (one not made yet — a synthetic one before its
// preparation — included); its runs then fail with that reason.
void readDatasets(const RunConfig& cfg, bool synthetic, std::map<std::string, Dataset>& loaded, std::map<std::string, std::string>& unloadable);

// Every (dataset, pipeline) pair whose pipeline needs what the dataset lacks, in one error, for
// the datasets of `loaded` whose type is synthetic or not as `synthetic` says.
void checkRequirements(const RunConfig& cfg, const std::map<std::string, Dataset>& loaded, const MatrixPipelines& made, bool synthetic);

}  // namespace bench
