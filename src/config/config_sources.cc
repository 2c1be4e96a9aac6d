#include "src/config/config_sources.h"

#include <algorithm>

#include "src/data/catalog.h"
#include "src/util/error.h"

namespace bench {

std::vector<std::string> configSources(const RunConfig& cfg) {
  std::vector<std::string> out;
  for (const DatasetSpec& d : cfg.datasets)
    if (!d.source.empty() && std::find(out.begin(), out.end(), d.source) == out.end()) out.push_back(d.source);
  return out;
}

std::vector<std::string> missingSources(const RunConfig& cfg, const DataStore& store) {
  const Catalog& catalog = defaultCatalog();
  std::vector<std::string> missing;
  for (const std::string& name : configSources(cfg)) {
    const DataState s = dataStatus(store, catalog.at(name)).state;
    if (s != DataState::Fetched && s != DataState::Mirror) missing.push_back(name);
  }
  return missing;
}

void useSources(RunConfig& cfg, const DataStore& store) {
  const std::vector<std::string> missing = missingSources(cfg, store);
  if (!missing.empty()) {
    std::string names;
    for (const std::string& m : missing) names += " " + m;
    throw Error(cfg.file + ": " + std::to_string(missing.size()) + " dataset(s) of the config are not fetched:" + names + "; run 'bench data fetch" +
                names + "' (or 'bench run --fetch " + cfg.file + "'); the cache is " + store.root);
  }
  const Catalog& catalog = defaultCatalog();
  for (DatasetSpec& d : cfg.datasets)
    if (!d.source.empty()) d.path = datasetPath(store, catalog.at(d.source));
}

}  // namespace bench
