#include "src/runner/requirements.h"

#include "datasets/loaders/registry.h"
#include "src/util/error.h"

namespace bench {

void readDatasets(const RunConfig& cfg, bool synthetic, std::map<std::string, Dataset>& loaded, std::map<std::string, std::string>& unloadable) {
  for (const auto& d : cfg.datasets) {
    if ((d.type == "synthetic") != synthetic) continue;
    try {
      loaded[d.name] = loadDataset(d);
      unloadable.erase(d.name);
    } catch (const std::exception& e) {
      unloadable[d.name] = e.what();
    }
  }
}
void checkRequirements(const RunConfig& cfg, const std::map<std::string, Dataset>& loaded, const MatrixPipelines& made, bool synthetic) {
  std::string unmet;
  for (const auto& d : cfg.datasets) {
    const auto data = loaded.find(d.name);
    if ((d.type == "synthetic") != synthetic || data == loaded.end()) continue;
    for (const auto& p : cfg.pipelines) {
      if (!p.runsOn(d.name)) continue;
      const std::string why = made.at(p.name)->unmetRequirement(data->second);
      if (!why.empty()) unmet += "\n  dataset '" + d.name + "' / pipeline '" + p.name + "': " + why;
    }
  }
  if (!unmet.empty())
    throw Error(cfg.file + ": some pipelines cannot run on some datasets (leave the pair out with the pipeline's only: [datasets]):" + unmet);
}

}  // namespace bench
