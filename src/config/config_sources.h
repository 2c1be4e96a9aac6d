#pragma once
// Datasets a config names by catalogue entry (`source: tum/fr1_xyz`): present before the matrix
// starts, or fetched (`bench run --fetch`), or an error that says which `bench data fetch` to run.
#include "src/config/config.h"
#include "src/data/fetch.h"

namespace bench {

// The catalogue names of the config's sources, in config order, without repeats.
std::vector<std::string> configSources(const RunConfig& cfg);

// Every source present (fetched, or in the mirror); with `fetch`, missing ones are fetched
// first. Updates each source dataset's path to where its data is. Throws listing every missing
// source and the command that fetches it.
void ensureSources(RunConfig& cfg, bool fetch, const DataStore& store, const FetchOptions& o);

}  // namespace bench
