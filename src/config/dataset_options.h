#pragma once
// The keys of a config's dataset entry (#14 item 1): one row per key — type, default, range,
// unit, one-line doc and how it is read — from which the entry is read (unknown keys, wrong
// types and ranges are errors naming file:line:key), `bench params dataset` and its section of
// docs/params.md come. Rows are read in table order, so a row may check the rows above it
// (source before type before path). What needs every key (the synthetic data's folder, the
// spec's own validate) follows the table; `perturb:` expands one entry into several datasets
// (parseDatasets in config.cc).
#include <string>
#include <vector>

#include "datasets/dataset_spec.h"
#include "src/io/yaml_reader.h"
#include "src/util/option_table.h"

namespace bench {

// The table: one custom row per key, read through the entry's Params (its keys' lines).
const OptionTable<DatasetSpec>& datasetTable();

// Reads one dataset entry by the table (perturbation levels not applied).
DatasetSpec readDatasetEntry(const YamlReader& r);

std::vector<OptionInfo> describeDatasetOptions();

}  // namespace bench
