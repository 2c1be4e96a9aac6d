#pragma once
// A generated synthetic corridor in a fresh scratch folder, loaded like any TUM-layout dataset;
// a folder read by a loader.
#include <string>

#include "datasets/dataset.h"
#include "datasets/loaders/registry.h"
#include "datasets/synthetic/generator.h"
#include "tests/test_paths.h"

namespace bench {

// The corridor generated into a fresh scratch folder; returns the folder.
inline std::string generatedCorridorFolder(const std::string& scratch_name, int frames, int width, int height) {
  SyntheticOptions o;
  o.frames = frames;
  o.width = width;
  o.height = height;
  const std::string dir = scratchDir(scratch_name);
  generateSynthetic(dir, o);
  return dir;
}

// A bench config: results in `out`, one TUM-layout dataset "tiny" at `dataset`, the given
// pipelines (YAML list items) and any extra top-level keys.
inline std::string tinyConfig(const std::string& out, const std::string& dataset, const std::string& pipelines, const std::string& extra = "") {
  return "name: t\noutput: " + out + "\ntimeout: 600\n" + extra + "datasets:\n  - name: tiny\n    type: tum\n    path: " + dataset +
         "\npipelines:\n" + pipelines;
}

// A dataset entry: the folder at `path` in the layout `type`, called `name`.
inline DatasetSpec folderSpec(const std::string& type, const std::string& path, const std::string& name = "t") {
  DatasetSpec s;
  s.name = name;
  s.type = type;
  s.path = path;
  return s;
}

// The folder at `path` read by the `type` loader.
inline Dataset loadFolder(const std::string& type, const std::string& path, const std::string& name = "t") {
  return loadDataset(folderSpec(type, path, name));
}

inline Dataset generatedCorridor(const std::string& scratch_name, const SyntheticOptions& o) {
  const std::string dir = scratchDir(scratch_name);
  generateSynthetic(dir, o);
  return loadFolder("tum", dir, "corridor");
}

}  // namespace bench
