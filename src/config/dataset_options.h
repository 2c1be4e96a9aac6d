#pragma once
// The keys of a config's dataset entry (#14 item 1): one row per key — type, default, range,
// unit, one-line doc and how it is read — from which the entry is read (unknown keys, wrong
// types and ranges are errors naming file:line:key), `bench params dataset` and its section of
// docs/params.md come. Rows are read in table order, so a row may check the rows above it
// (source before type before path). What needs every key (the synthetic data's folder, the
// spec's own validate) follows the table; `perturb:` expands one entry into several datasets
// (parseDatasets in config.cc).
#include <functional>
#include <string>
#include <vector>

#include "datasets/dataset_spec.h"
#include "src/io/yaml_reader.h"
#include "src/util/option_table.h"

namespace bench {

struct DatasetKey {
  std::string key, type, default_value, range, unit, doc;
  // Reads the key into the spec when the entry has it (not called when it does not); null: read
  // by parseDatasets (perturb, perturb_mode).
  std::function<void(const YamlReader& entry, DatasetSpec& d)> read;
  bool always = false;  // read is called also when the key is absent (required keys, defaults that depend on others)
};

const std::vector<DatasetKey>& datasetKeys();

// Reads one dataset entry by the table (perturbation levels not applied).
DatasetSpec readDatasetEntry(const YamlReader& r);

std::vector<OptionInfo> describeDatasetOptions();

}  // namespace bench
