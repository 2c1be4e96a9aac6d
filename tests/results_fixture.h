#pragma once
// Results folders as `bench run` writes them (manifest.json, runs/D/P/rep-K/{metrics,spec,
// versions}.json), made without running anything: the results database's and the history's
// tests build many sessions from them.
#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "src/io/json_file.h"
#include "src/util/text.h"

namespace bench {
namespace testing_results {
namespace fs = std::filesystem;

struct Cell {
  std::string dataset, pipeline;
  std::vector<double> ate;  // one run per value; NaN: a failed run
  int extra_figures = 0;    // more numbers in each metrics.json (a large import)
};

// A results folder as bench run writes it: manifest.json and runs/D/P/rep-K/{metrics,spec,versions}.json.
inline std::string makeFolder(const std::string& root, const std::string& name, const std::string& started, const std::string& revision,
                              const std::vector<Cell>& cells, const nlohmann::json& params = {{"ratio", 0.8}}) {
  const fs::path dir = fs::path(root) / name;
  fs::create_directories(dir);
  writeJsonFile((dir / "manifest.json").string(), {{"name", name},
                                                   {"started_utc", started},
                                                   {"config_hash", "c0ffee"},
                                                   {"versions", {{"git_revision", revision}}},
                                                   {"machine", {{"host", "vm"}, {"cpu", "AMD EPYC"}, {"cores", 2}}}});
  for (const Cell& c : cells)
    for (std::size_t k = 0; k < c.ate.size(); ++k) {
      const fs::path run = dir / "runs" / c.dataset / c.pipeline / ("rep-" + std::to_string(k));
      fs::create_directories(run);
      const nlohmann::json spec = {{"pipeline", {{"name", c.pipeline}, {"type", "sfm"}, {"params", params}}}, {"dataset", {{"name", c.dataset}}}};
      nlohmann::json m = {{"dataset", c.dataset},
                          {"pipeline", c.pipeline},
                          {"dataset_type", "synthetic"},
                          {"pipeline_type", "sfm"},
                          {"repeat", static_cast<int>(k)},
                          {"seed", static_cast<int>(k) + 1},
                          {"identity",
                           {{"dataset", "d1"},
                            {"data", "f1"},
                            {"pipeline", hashText(spec.dump())},
                            {"evaluation", "e1"},
                            {"seed", static_cast<int>(k) + 1},
                            {"revision", revision},
                            {"hash", hashText(name + c.dataset + c.pipeline + std::to_string(k) + revision)}}},
                          {"timing", {{"wall_s", 2.5 + static_cast<double>(k)}, {"cpu_s", 3.0}, {"peak_rss_mb", 100.0}}},
                          {"finished_utc", started}};
      if (std::isnan(c.ate[k])) {
        m["status"] = "failed";
        m["error"] = "evaluation: only 2 matched poses";
      } else {
        m["status"] = "ok";
        m["eval"] = {{"ape", {{"translation_m", {{"rmse", c.ate[k]}, {"mean", 0.9 * c.ate[k]}}}}},
                     {"registered", {{"fraction", 1.0}, {"count", 16}}},
                     {"alignment", {{"rotation", {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}}}}};  // an array: stays in metrics only
        for (int e = 0; e < c.extra_figures; ++e) m["extra"]["f" + std::to_string(e)] = e;
      }
      writeJsonFile((run / "metrics.json").string(), m);
      writeJsonFile((run / "spec.json").string(), spec);
      writeJsonFile((run / "versions.json").string(), {{"colmap", "3.8"}});
    }
  return dir.string();
}

}  // namespace testing_results
}  // namespace bench
