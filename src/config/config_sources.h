#pragma once
// Datasets a config names by catalogue entry (`source: tum/fr1_xyz`): present before the matrix
// starts, or fetched first (`bench run --fetch`, which src/data/fetch.h does), or an error that
// says which `bench data fetch` to run.
#include <string>
#include <vector>

#include "src/config/config.h"
#include "src/data/data_paths.h"

namespace bench {

// The catalogue names of the config's sources, in config order, without repeats.
std::vector<std::string> configSources(const RunConfig& cfg);

// The sources neither fetched nor in the mirror, in config order.
std::vector<std::string> missingSources(const RunConfig& cfg, const DataStore& store);

// Every source present, else an error listing every missing one and the command that fetches
// it. Updates each source dataset's path to where its data is.
void useSources(RunConfig& cfg, const DataStore& store);

}  // namespace bench
