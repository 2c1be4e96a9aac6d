#pragma once
// What one cell of the matrix is: (dataset, pipeline, repeat) with its seed, threads, timeout,
// evaluation and the fingerprint of its data; written as spec.json into the run folder, read
// back by the cell's process and by the identity of a run (identity.h).
#include <nlohmann/json.hpp>
#include <string>

#include "datasets/dataset_spec.h"
#include "src/config/config.h"

namespace bench {

struct CellSpec {
  DatasetSpec dataset;
  PipelineSpec pipeline;
  int repeat = 0;
  unsigned seed = 1;
  int threads = 1;
  double timeout = 3600;
  EvalOptions eval;
  std::string data_fingerprint;  // what the dataset spec loaded when the matrix was planned (identity.h)
  nlohmann::json toJson() const;
  static CellSpec fromJson(const nlohmann::json& j);
  std::string label() const;  // "dataset / pipeline #repeat"
};

}  // namespace bench
